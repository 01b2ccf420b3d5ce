// CPU cost of an estimator from the measured durations of its single updates: median, 99th
// percentile and maximum, per update and per joint-sample (an update processes one sample of
// every joint). Percentiles interpolate linearly between order statistics (the "type 7"
// definition of R and NumPy's default): p-th percentile of sorted x_0..x_(n-1) is
// x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)), h = (n - 1) p / 100.
// See docs/metrics.md (CPU cost). Host-dependent figures: compare them on one machine only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

namespace estbench {

struct CpuCostSummary {
    std::size_t update_count = 0;
    std::size_t joint_count = 0;
    double median_ns_per_update = std::numeric_limits<double>::quiet_NaN();
    double p99_ns_per_update = std::numeric_limits<double>::quiet_NaN();
    double max_ns_per_update = std::numeric_limits<double>::quiet_NaN();
    double median_ns_per_joint_sample = std::numeric_limits<double>::quiet_NaN();
    double p99_ns_per_joint_sample = std::numeric_limits<double>::quiet_NaN();
    double max_ns_per_joint_sample = std::numeric_limits<double>::quiet_NaN();
};

// The p-th percentile (0 <= p <= 100) of `values` (any order; NaN for none). Throws
// std::invalid_argument for p outside [0, 100] or a NaN value.
double percentile(std::span<const double> values, double p);

// update_ns: the duration of each timed update (ns); joint_count > 0 (throws
// std::invalid_argument otherwise, or for a negative or NaN duration). An empty span gives
// NaN figures.
CpuCostSummary summarize_cpu_cost(std::span<const double> update_ns, std::size_t joint_count);
CpuCostSummary summarize_cpu_cost(std::span<const std::int64_t> update_ns, std::size_t joint_count);

}  // namespace estbench
