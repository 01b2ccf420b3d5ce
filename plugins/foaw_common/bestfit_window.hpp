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
//       line itself, a_i + b_i tau, tested at every sample j = 0..i;
//   anchored_at_newest (Sinclair's cvelocity.c, phobos): the line through x_k with slope b_i,
//       tested at j = 1..i-1, like end-fit.
// Window i = 1 always passes. At the first window that fails, the previous window's slope is
// returned.
//
// Two algorithms with identical outputs (same window, same slope, for every input):
//
//   plain, O(n^2) per sample: every residual of every window, as defined above.
//
//   incremental, O(n log n) per sample (amortized O(1) plus two O(log n) queries per window;
//       windows up to kPlainWindows = 16 are tested plainly, which is cheaper that short):
//       both band tests are "every residual r_j = xi_j + b_i dt_j - a_i lies in [-d, d]" (a_i
//       the intercept at t_k; a_i = 0 for the anchored line), i.e.
//           max_j (xi_j + b_i dt_j) - a_i <= d   and   min_j (xi_j + b_i dt_j) - a_i >= -d,
//       a support query of the points (dt_j, xi_j) in the direction (b_i, 1). The points arrive
//       in increasing dt (going back in time), so their upper and lower convex hulls grow by
//       Andrew's monotone chain (support_chain.hpp) and the extremes are found on the hulls.
//
// Why the outputs are identical and not merely close. Every quantity the plain test compares
// is computed from the same doubles the queries see, each with a handful of roundings: the
// plain residual is within 5 u S of its exact value, the query's value within 2 u S per hull
// vertex the rounded turn tests may have misjudged (at most n of them) -- u = 2^-53 and
//   S = Y + |a_i| + |b_i| dt_i + d  (+ 2|x_k| + Y for the anchored line, whose residual
//       fl(x_{k-j} - fl(x_k - fl(b dt_j))) rounds at the magnitude of the positions),
//   Y = max_j |xi_j|.
// The incremental test widens and narrows the band by m = 2^-40 (n + 4) S, several hundred
// times that error sum: extremes inside the narrowed band certainly pass the plain test,
// extremes outside the widened band certainly fail it, and a window in between (a residual
// within about 1e-12 S of the band edge, which quantized data produce) is decided by running
// the plain test of that window. The hulls' intercept is fl(fl(S_x - b S_t) * fl(1/n)), within
// 2 u |a_i| of the plain test's fl(fl(S_x - b S_t) / n): one more term of the error sum, far
// below m (S >= |a_i|), so the certain decisions stay certain. As for end-fit (endfit_window.hpp), this needs IEEE double
// arithmetic without contraction into fused multiply-adds (-ffp-contract=off).
#pragma once

#include "foaw_common/band_lanes.hpp"
#include "foaw_common/sample_history.hpp"
#include "foaw_common/support_chain.hpp"
#include "foaw_common/window_choice.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <vector>

namespace estbench::foaw {

enum class BandTest { least_squares_line = 0, anchored_at_newest = 1 };

// The running sums of window i and its least-squares line, as both algorithms compute them.
class LeastSquaresSums {
public:
    // Adds sample i (tau = -dt_i, xi = x_{k-i} - x_k) and returns window i's slope.
    double add(double tau, double xi, std::size_t i) {
        accumulate(tau, xi, i);
        slope_ = numerator() / denominator();
        return slope_;
    }
    // add() in two parts, for a caller that divides two windows' slopes at once: the sums,
    // then the slope numerator() / denominator() handed back by set_slope().
    void accumulate(double tau, double xi, std::size_t i) {
        sum_t_ += tau;
        sum_tt_ += tau * tau;
        sum_x_ += xi;
        sum_tx_ += tau * xi;
        n_ = static_cast<double>(i + 1);
    }
    double numerator() const { return n_ * sum_tx_ - sum_t_ * sum_x_; }
    double denominator() const { return n_ * sum_tt_ - sum_t_ * sum_t_; }
    void set_slope(double slope) { slope_ = slope; }
    // The least-squares line at t_k: intercept_numerator() / count().
    double intercept() const { return intercept_numerator() / n_; }
    double intercept_numerator() const { return sum_x_ - slope_ * sum_t_; }
    double count() const { return n_; }
    double sum_x() const { return sum_x_; }
    double sum_t() const { return sum_t_; }
    // The same within 2 ulps, by a multiplication with 1 / n (computed off the critical path):
    // the slope's and the intercept's divisions in a row were ~20 % of a hull window's time,
    // and the hull test only needs the intercept to within its margin (see above).
    double intercept_near(double inverse_n) const { return intercept_numerator() * inverse_n; }

private:
    double sum_t_ = 0.0, sum_tt_ = 0.0, sum_x_ = 0.0, sum_tx_ = 0.0;
    double n_ = 1.0, slope_ = 0.0;
};

// The plain band test of window i for the least-squares line with the given intercept.
inline bool least_squares_line_passes(const SeriesWindow& w, double slope, double intercept,
                                      std::size_t i, double band) {
    const double x_newest = w.value[0];
    for (std::size_t j = 0; j <= i; ++j) {
        const double residual = (w.value[j] - x_newest) - (intercept - slope * w.dt[j]);
        if (!within_band(residual, band)) return false;
    }
    return true;
}

// The plain O(n^2) reference.
inline WindowChoice bestfit_plain(const SeriesWindow& w, BandTest test, double band) {
    const double x_newest = w.value[0];
    LeastSquaresSums sums;  // sample 0 contributes tau = xi = 0
    WindowChoice choice;
    for (std::size_t i = 1; i <= w.intervals; ++i) {
        const double slope = sums.add(-w.dt[i], w.value[i] - x_newest, i);
        if (i >= 2) {
            const bool passes = test == BandTest::anchored_at_newest
                                    ? anchored_line_passes(w.value, w.dt, slope, i, band)
                                    : least_squares_line_passes(w, slope, sums.intercept(), i, band);
            if (!passes) break;
        }
        choice.slope = slope;
        choice.intervals = static_cast<std::uint32_t>(i);
    }
    return choice;
}

// The hulls the incremental algorithm builds at each sample, and the plainly tested windows'
// lines; kept between calls to reuse their memory.
struct BestFitScratch {
    SupportChain upper;  // points (dt_j, xi_j)
    SupportChain lower;  // points (dt_j, -xi_j)
    // Per plainly tested window i (index i): xi_i = x_{k-i} - x_k, and the line's slope and
    // intercept with the numerators, denominators and sum of tau they are computed from.
    std::vector<double> xi, slope, intercept, numerator, denominator, sum_t;
};

// The O(n log n) algorithm: same window, same slope as bestfit_plain for every input. Windows
// up to kPlainWindows are tested plainly (O(i) each is then cheaper than building hulls: on
// noisy data most windows end there); from the next one on, the hulls are built from every
// sample the test covers and grow by one point per window. (Tests pass plain_windows = 1 to
// run the hulls on every window.)
inline constexpr std::size_t kPlainWindows = 16;

// Windows 1..last by the plain test, as bestfit_plain does, with the same expressions for
// every quantity (so the same choice), in three passes: the running sums of every window, then
// all slopes and intercepts four per vector division (independent of one another, so they
// pipeline instead of waiting on the divider window after window), then the band tests in
// order, four residuals per step (band_lanes.hpp). A window after the first failure had its
// line computed for nothing: cheap next to the latency it saves. Returns false at the first
// window that fails (`choice` then holds the last one that passed); otherwise `sums` holds
// window `last` and its slope. Compiled twice, for AVX2 and for the baseline (below).
ESTBENCH_LANES_INLINE bool plain_windows_pass_body(const SeriesWindow& w, BandTest test,
                                                   double band, std::size_t last,
                                                   BestFitScratch& scratch,
                                                   LeastSquaresSums& sums, WindowChoice& choice) {
    const bool anchored = test == BandTest::anchored_at_newest;
    const double x_newest = w.value[0];
    double* xi = scratch.xi.data();
    for (std::size_t j = 0; j <= last; ++j) xi[j] = w.value[j] - x_newest;
    choice.slope = sums.add(-w.dt[1], xi[1], 1);  // window 1 always passes
    choice.intervals = 1;
    if (last < 2) return true;

    LeastSquaresSums running = sums;
    double* numerator = scratch.numerator.data();
    double* denominator = scratch.denominator.data();
    double* intercept = scratch.intercept.data();  // sum_x until the intercepts replace it
    double* sum_t = scratch.sum_t.data();
    for (std::size_t i = 2; i <= last; ++i) {
        running.accumulate(-w.dt[i], xi[i], i);
        numerator[i] = running.numerator();
        denominator[i] = running.denominator();
        intercept[i] = running.sum_x();
        sum_t[i] = running.sum_t();
    }
    double* slope = scratch.slope.data();
    lanes::divide(numerator, denominator, slope, 2, last);
    if (!anchored) {
        // LeastSquaresSums::intercept() of every window: (sum_x - slope sum_t) / n.
        for (std::size_t i = 2; i <= last; ++i) {
            numerator[i] = intercept[i] - slope[i] * sum_t[i];
            denominator[i] = static_cast<double>(i + 1);
        }
        lanes::divide(numerator, denominator, intercept, 2, last);
    }
    for (std::size_t i = 2; i <= last; ++i) {
        const bool passes =
            anchored ? lanes::anchored_residuals_within(w.value, w.dt, slope[i], i, band)
                     : lanes::least_squares_residuals_within(xi, w.dt, slope[i], intercept[i], i,
                                                             band);
        if (!passes) return false;
        choice.slope = slope[i];
        choice.intervals = static_cast<std::uint32_t>(i);
    }
    running.set_slope(slope[last]);
    sums = running;
    return true;
}

#ifdef ESTBENCH_LANES_AVX2
[[gnu::target("avx2"), gnu::noinline]] inline bool plain_windows_pass_avx2(
    const SeriesWindow& w, BandTest test, double band, std::size_t last, BestFitScratch& scratch,
    LeastSquaresSums& sums, WindowChoice& choice) {
    return plain_windows_pass_body(w, test, band, last, scratch, sums, choice);
}
#endif

[[gnu::noinline]] inline bool plain_windows_pass_baseline(const SeriesWindow& w, BandTest test,
                                                          double band, std::size_t last,
                                                          BestFitScratch& scratch,
                                                          LeastSquaresSums& sums,
                                                          WindowChoice& choice) {
    return plain_windows_pass_body(w, test, band, last, scratch, sums, choice);
}

inline bool plain_windows_pass(const SeriesWindow& w, BandTest test, double band,
                               std::size_t last, BestFitScratch& scratch, LeastSquaresSums& sums,
                               WindowChoice& choice) {
    for (std::vector<double>* v : {&scratch.xi, &scratch.slope, &scratch.intercept,
                                   &scratch.numerator, &scratch.denominator, &scratch.sum_t})
        if (v->size() < last + 1) v->resize(last + 1);
#ifdef ESTBENCH_LANES_AVX2
    if (lanes::use_avx2())
        return plain_windows_pass_avx2(w, test, band, last, scratch, sums, choice);
#endif
    return plain_windows_pass_baseline(w, test, band, last, scratch, sums, choice);
}

inline WindowChoice bestfit_incremental(const SeriesWindow& w, BandTest test, double band,
                                        BestFitScratch& scratch,
                                        std::size_t plain_windows = kPlainWindows) {
    // 2^-40 = 8192 u: the relative margin per window sample. The floor covers subnormals.
    constexpr double kMarginScale = 0x1p-40;
    constexpr double kMarginFloor = 1e-300;
    const bool anchored = test == BandTest::anchored_at_newest;
    const double x_newest = w.value[0];
    const double position_scale = anchored ? 2.0 * std::fabs(x_newest) : 0.0;
    LeastSquaresSums sums;
    WindowChoice choice;
    const std::size_t plain_last = std::min(w.intervals, std::max<std::size_t>(plain_windows, 1));
    if (!plain_windows_pass(w, test, band, plain_last, scratch, sums, choice)) return choice;
    if (plain_last == w.intervals) return choice;
    scratch.upper.clear();
    scratch.lower.clear();
    scratch.upper.reserve(w.intervals + 1);
    scratch.lower.reserve(w.intervals + 1);
    std::size_t next_point = anchored ? 1 : 0;  // the next sample j to add to the hulls
    double spread = 0.0;  // Y = max |xi_j| over the points in the hulls
    for (std::size_t i = plain_last + 1; i <= w.intervals; ++i) {  // i >= 2
        const double slope = sums.add(-w.dt[i], w.value[i] - x_newest, i);
        // The hulls decide with an intercept within 2 ulps of the plain test's (2 u |a_i|,
        // inside the margin's share for |a_i|); a near-tie gets the exact one.
        const double intercept =
            anchored ? 0.0 : sums.intercept_near(1.0 / static_cast<double>(i + 1));
        // The hulls hold the samples the test of window i covers: j = 0..i, or 1..i-1.
        const std::size_t newest_tested = anchored ? i - 1 : i;
        for (; next_point <= newest_tested; ++next_point) {
            const double x = w.dt[next_point];
            const double y = w.value[next_point] - x_newest;
            scratch.upper.add(x, y);
            scratch.lower.add(x, -y);
            spread = std::max(spread, std::fabs(y));
        }
        const double highest = scratch.upper.max_value(slope) - intercept;
        const double lowest = -scratch.lower.max_value(-slope) - intercept;
        const double scale = position_scale + (anchored ? 2.0 : 1.0) * spread +
                             std::fabs(intercept) + std::fabs(slope) * w.dt[i] + band;
        const double margin = kMarginScale * static_cast<double>(i + 4) * scale + kMarginFloor;
        bool passes;
        if (highest <= band - margin && lowest >= -band + margin) {
            passes = true;
        } else if (highest > band + margin || lowest < -band - margin) {
            passes = false;
        } else {  // a near-tie, or not finite: the plain test decides
            ++choice.exact_checks;
            passes = anchored ? anchored_line_passes(w.value, w.dt, slope, i, band)
                              : least_squares_line_passes(w, slope, sums.intercept(), i, band);
        }
        if (!passes) break;
        choice.slope = slope;
        choice.intervals = static_cast<std::uint32_t>(i);
    }
    return choice;
}

}  // namespace estbench::foaw
