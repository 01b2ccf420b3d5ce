// The delay of an estimate: tau* = argmin over tau in [min, max] of RMSE(xhat(t), x(t - tau)),
// to sub-sample resolution from the dense truth, and the jitter RMSE(xhat(t), x(t - tau*)).
//
// Two stages, so that a 15 s estimate at 10 kHz costs a few passes over its samples:
//  1. Coarse: f(tau) on a grid of step max(T/2, range/coarse_steps) (T: the estimates' mean
//     sample period), on at most coarse_samples evenly spaced estimates, with the truth
//     linearly interpolated between reports. One pass serves every series.
//  2. Refine, on every estimate, with the quintic Hermite truth: safeguarded Newton iterations
//     on f'(tau) = 0 inside one coarse step either side of the coarse minimum; a step that
//     leaves the bracket is replaced by bisection. Stops when a step is below tolerance_s.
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
    std::size_t coarse_samples = 2048;  // estimates used by the coarse grid
    std::size_t coarse_steps = 256;     // at most this many coarse steps over the range
    double tolerance_s = 1e-9;
    int max_iterations = 40;
};

struct DelayEstimate {
    double delay_s = std::numeric_limits<double>::quiet_NaN();
    double jitter = std::numeric_limits<double>::quiet_NaN();  // RMSE at delay_s
    int refine_passes = 0;  // full passes over the estimates in stage 2
};

// One estimate per series. Every t_k - tau for tau in [min_s, max_s] must lie within the
// truth; an empty `instants` gives NaN. Throws ScoringError for a bad range.
std::vector<DelayEstimate> find_delays(const TruthInterpolator& truth,
                                       const EstimateInstants& instants,
                                       const std::vector<DelaySeries>& series,
                                       const DelaySearchOptions& options);

}  // namespace estbench
