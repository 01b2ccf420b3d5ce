// What a FOAW window finder returns, and the one band test of a line anchored at the newest
// sample, shared by the plain and the incremental end-fit and by best-fit's anchored convention.
//
// Compile with -ffp-contract=off: the equality of the plain and incremental end-fit relies on
// every residual being computed with separately rounded operations (see endfit_window.hpp).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

namespace estbench::foaw {

// The slope of the window chosen at one sample.
struct WindowChoice {
    double slope = 0.0;             // units of the series per second
    std::uint32_t intervals = 1;    // window length i: samples x_k .. x_{k-i}
    std::uint32_t exact_checks = 0; // incremental methods only: windows decided by the plain test
    std::uint32_t bound_passes = 0; // incremental best-fit only: windows passed on running bounds
};

// Residual of sample j from the line through (t_k, x_k) with the given slope:
// x_{k-j} - (x_k - slope * (t_k - t_{k-j})). Both end-fit algorithms evaluate exactly this.
inline double anchored_residual(double x_newest, double x_j, double slope, double dt_j) {
    return x_j - (x_newest - slope * dt_j);
}

inline bool within_band(double residual, double band) { return std::fabs(residual) <= band; }

// The plain band test of window `intervals` for a line anchored at the newest sample:
// every sample j = 1 .. intervals-1 within the band.
inline bool anchored_line_passes(const double* value, const double* dt, double slope,
                                 std::size_t intervals, double band) {
    const double x_newest = value[0];
    for (std::size_t j = 1; j < intervals; ++j)
        if (!within_band(anchored_residual(x_newest, value[j], slope, dt[j]), band)) return false;
    return true;
}

}  // namespace estbench::foaw
