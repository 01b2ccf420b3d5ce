// The plain band tests of a FOAW window, two samples per step in the lanes of an SSE2 vector
// (GCC/Clang vector extensions). Each lane computes the plain test's residual by the same
// operations in the same order and compares |r| <= d as within_band() does (|r| by clearing the
// sign bit, as std::fabs; a NaN residual fails), so a window passes here exactly when it passes
// the plain loop. Unlike the loops, a window's residuals are all computed: no early exit inside
// a window (callers still stop at the first window that fails). Compile with -ffp-contract=off.
#pragma once

#include "foaw_common/window_choice.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace estbench::foaw::lanes {

using Lanes = double __attribute__((vector_size(16)));
using Mask = std::int64_t __attribute__((vector_size(16)));  // all ones or 0 per lane

inline Lanes load(const double* p) {
    Lanes v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
inline Lanes splat(double x) { return Lanes{x, x}; }

// All ones where |r| <= band.
inline Mask within(Lanes r, Lanes band) {
    const Lanes magnitude = reinterpret_cast<Lanes>(reinterpret_cast<Mask>(r) & Mask{INT64_MAX, INT64_MAX});
    return magnitude <= band;
}

// least_squares_line_passes (bestfit_window.hpp) with xi[j] = x_{k-j} - x_k given: every
// residual xi_j - (intercept - slope dt_j), j = 0..i, within the band.
inline bool least_squares_residuals_within(const double* xi, const double* dt, double slope,
                                           double intercept, std::size_t i, double band) {
    const Lanes s = splat(slope), a = splat(intercept), d = splat(band);
    Mask ok = {-1, -1};
    std::size_t j = 0;
    for (; j + 1 <= i; j += 2) ok &= within(load(xi + j) - (a - s * load(dt + j)), d);
    const bool passes = (ok[0] & ok[1]) != 0;
    return j == i ? passes && within_band(xi[j] - (intercept - slope * dt[j]), band) : passes;
}

// anchored_line_passes (window_choice.hpp): every anchored_residual, j = 1..intervals-1.
inline bool anchored_residuals_within(const double* value, const double* dt, double slope,
                                      std::size_t intervals, double band) {
    const double x_newest = value[0];
    const Lanes s = splat(slope), x = splat(x_newest), d = splat(band);
    Mask ok = {-1, -1};
    std::size_t j = 1;
    for (; j + 1 < intervals; j += 2) ok &= within(load(value + j) - (x - s * load(dt + j)), d);
    const bool passes = (ok[0] & ok[1]) != 0;
    return j < intervals
               ? passes && within_band(anchored_residual(x_newest, value[j], slope, dt[j]), band)
               : passes;
}

}  // namespace estbench::foaw::lanes
