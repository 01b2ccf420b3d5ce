// The delay of an estimate: tau* = argmin over tau in [min, max] of RMSE(xhat(t), x(t - tau)),
// to sub-sample resolution from the dense truth, and the jitter RMSE(xhat(t), x(t - tau*)).
//
// Three stages, so that a 15 s estimate at 10 kHz costs a few sweeps over its samples:
//  1. Coarse: f(tau) on a grid of step max(T/2, range/coarse_steps) (T: the estimates' mean
//     sample period), on every ceil(n/coarse_samples)-th estimate, with the truth linearly
//     interpolated between reports.
//  2. Subset refinement, on the same subset with the quintic Hermite truth (when the subset is
//     at most a quarter of the estimates): the root of f'(tau), starting in a bracket of two
//     coarse steps either side of the coarse minimum, by Gauss-Newton steps (which may carry
//     the bracket further out, downhill) until f' has changed sign, then Illinois regula falsi
//     on the bracket (bisection when a step leaves it).
//  3. Full refinement: the same iterations on every estimate, from the subset's minimum, until
//     a step is below tolerance_s or could lower f by less than relative_tolerance of it
//     (in the speed matrix's 10 kHz runs, seed 1: 5.7 sweeps per series on average, 15.5 per
//     run, most of them for a few series).
// Every series (joint x quantity) is refined in the same sweeps, each at its own shift.
// See docs/metrics.md (Delay).
#pragma once

#include "scoring/shifted_error.hpp"

#include <limits>
#include <vector>

namespace estbench {

struct DelaySeries {
    EstimateValues estimates;
    std::size_t joint = 0;
    int derivative_order = 1;  // 1: velocity, 2: acceleration
};

struct DelaySearchOptions {
    double min_s = -0.05;
    double max_s = 0.5;
    std::size_t coarse_samples = 256;  // estimates used by stages 1 and 2
    std::size_t coarse_steps = 128;    // at most this many coarse steps over the range
    // Below ~1e-7 s, f(tau) of accelerations carries the truth's own rounding (amplified by the
    // interpolant's derivatives); 1e-8 s is 1/10000 of a 10 kHz sample period.
    double tolerance_s = 1e-8;
    // And stop when a further step could lower f by less than this share of f (the jitter by
    // half of it): the delay is then within sqrt(1e-9 n) of its own statistical error (1 % for
    // n = 10^5 estimates). Below that, f' of a noisy estimate steps at every report time (the
    // truth's rounding times the noise), and chasing its root costs sweeps for nothing.
    double relative_tolerance = 1e-9;
    int max_iterations = 40;
};

struct DelayEstimate {
    double delay_s = std::numeric_limits<double>::quiet_NaN();
    double jitter = std::numeric_limits<double>::quiet_NaN();  // RMSE at delay_s
    int full_sweeps = 0;  // stage-3 sweeps over all estimates (shared by all series)
};

// One estimate per series. Every t_k - tau for tau in [min_s, max_s] must lie within the
// truth; an empty `instants` gives NaN. Throws ScoringError for a bad range.
std::vector<DelayEstimate> find_delays(const ScoringTruth& truth, const EstimateInstants& instants,
                                       const std::vector<DelaySeries>& series,
                                       const DelaySearchOptions& options);

}  // namespace estbench
