// The mean squared error of estimated quantities against the truth shifted in time, and its
// first two derivatives in the shift: the function the delay search minimizes.
//
//   f(tau)   = mean_k (xhat_k - x(t_k - tau))^2
//   f'(tau)  = 2 mean_k e_k x'(t_k - tau)          (e_k = xhat_k - x(t_k - tau))
//   f''(tau) ~ 2 mean_k x'(t_k - tau)^2            (Gauss-Newton: the exact f'' also has
//                                                   -2 mean_k e_k x''(t_k - tau))
// where x is the truth interpolant's derivative of order r (1: velocity, 2: acceleration) and
// x' the next one, from one quintic Hermite interpolant. The Gauss-Newton curvature is always
// >= 0 and avoids x'' (for accelerations the interpolant's 4th derivative, which amplifies
// the truth's rounding by ~720/h^4); the term it drops averages out when the errors are
// uncorrelated with x'' and vanishes at a perfect fit.
//
// One sweep over the estimates evaluates many series, each at its own shift, block by block
// of estimates: a block's truth rows are loaded once for all series and stay in cache. On a
// report grid, four estimates per vector step (AVX2 where available: scoring/vector_isa.hpp).
#pragma once

#include "scoring/scoring_truth.hpp"

#include <cstddef>
#include <span>

namespace estbench {

// The estimate instants t_k = time_s[k * stride], k < count. on_report_grid: every instant is
// a report time of a uniform truth (within 1e-6 report steps), so that a shift moves every
// sample by the same fraction of a report step and one set of weights serves all (fast path).
struct EstimateInstants {
    const double* time_s = nullptr;
    std::size_t count = 0;
    std::size_t stride = 1;
    bool on_report_grid = false;
    double at(std::size_t k) const { return time_s[k * stride]; }
};

// One estimated quantity: xhat_k = values[k * stride] (the same k as the instants).
struct EstimateValues {
    const double* values = nullptr;
    std::size_t stride = 1;
    double at(std::size_t k) const { return values[k * stride]; }
};

struct ShiftedSeries {
    EstimateValues estimates;
    std::size_t joint = 0;
    int derivative_order = 1;  // 1: velocity, 2: acceleration
    double tau_s = 0.0;
};

struct ShiftedError {
    double mean_squared = 0.0;  // f
    double slope = 0.0;         // f'  (per s)
    double curvature = 0.0;     // Gauss-Newton f'' (per s^2)
};

// f (and, if with_derivatives, f' and f'') of every series at its tau_s, in one sweep; out has
// one element per series. Every t_k - tau_s must lie within the truth's report times.
void shifted_errors(const ScoringTruth& truth, const EstimateInstants& instants,
                    std::span<const ShiftedSeries> series, bool with_derivatives,
                    std::span<ShiftedError> out);

ShiftedError shifted_error(const ScoringTruth& truth, const EstimateInstants& instants,
                           const ShiftedSeries& series, bool with_derivatives);

}  // namespace estbench
