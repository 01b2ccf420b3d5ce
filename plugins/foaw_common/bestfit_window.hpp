// Best-fit FOAW window choice: the slope of window i is the least-squares slope through the
// i + 1 samples x_k .. x_{k-i} at their actual times,
//
//   b_i = (n S_tx - S_t S_x) / (n S_tt - S_t^2),  n = i + 1,
//
// with sums over j = 0..i of tau_j = t_{k-j} - t_k and xi_j = x_{k-j} - x_k (relative to the
// newest sample, for conditioning). For equal steps T this is the seed paper's equation (17),
// 6 (n' sum x_{k-j} - 2 sum j x_{k-j}) / (T n' (n'+1) (n'+2)) with n' = i.
//
// The seed paper does not say which line the band test uses; both published conventions:
//   least_squares_line (default; Kikuuwe's foaw.m, iCub's AWLinEstimator): the least-squares
//       line itself, a + b_i tau, tested at every sample j = 0..i;
//   anchored_at_newest (Sinclair's cvelocity.c, phobos): the line through x_k with slope b_i,
//       tested at j = 1..i-1, like end-fit.
// Window i = 1 always passes. At the first window that fails, the previous window's slope is
// returned. Cost: O(i) per window tested, O(n^2) per sample at the cap.
#pragma once

#include "foaw_common/sample_history.hpp"
#include "foaw_common/window_choice.hpp"

#include <cmath>
#include <cstddef>

namespace estbench::foaw {

enum class BandTest { least_squares_line = 0, anchored_at_newest = 1 };

inline WindowChoice bestfit_choose(const SeriesWindow& w, BandTest test, double band) {
    const double x_newest = w.value[0];
    // Sums over j = 0..i; sample 0 contributes tau = xi = 0.
    double sum_t = 0.0, sum_tt = 0.0, sum_x = 0.0, sum_tx = 0.0;
    WindowChoice choice;
    for (std::size_t i = 1; i <= w.intervals; ++i) {
        const double tau = -w.dt[i];
        const double xi = w.value[i] - x_newest;
        sum_t += tau;
        sum_tt += tau * tau;
        sum_x += xi;
        sum_tx += tau * xi;
        const double n = static_cast<double>(i + 1);
        const double slope = (n * sum_tx - sum_t * sum_x) / (n * sum_tt - sum_t * sum_t);
        bool passes = true;
        if (i >= 2) {
            if (test == BandTest::anchored_at_newest) {
                passes = anchored_line_passes(w.value, w.dt, slope, i, band);
            } else {
                const double intercept = (sum_x - slope * sum_t) / n;  // the line at t_k
                for (std::size_t j = 0; j <= i && passes; ++j) {
                    const double residual = (w.value[j] - x_newest) - (intercept - slope * w.dt[j]);
                    passes = within_band(residual, band);
                }
            }
        }
        if (!passes) break;
        choice.slope = slope;
        choice.intervals = static_cast<std::uint32_t>(i);
    }
    return choice;
}

}  // namespace estbench::foaw
