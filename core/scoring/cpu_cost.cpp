#include "scoring/cpu_cost.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

namespace {

double sorted_percentile(const std::vector<double>& sorted, double p) {
    if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
    const double h = static_cast<double>(sorted.size() - 1) * p / 100.0;
    const auto below = static_cast<std::size_t>(std::floor(h));
    if (below + 1 >= sorted.size()) return sorted.back();
    return sorted[below] + (h - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

void check_percentile(double p) {
    if (!(p >= 0.0 && p <= 100.0))
        throw std::invalid_argument("percentile " + std::to_string(p) +
                                    ": expected a number in [0, 100]");
}

}  // namespace

double percentile(std::span<const double> values, double p) {
    check_percentile(p);
    std::vector<double> sorted(values.begin(), values.end());
    if (std::any_of(sorted.begin(), sorted.end(), [](double v) { return std::isnan(v); }))
        throw std::invalid_argument("percentile of values that include NaN");
    std::sort(sorted.begin(), sorted.end());
    return sorted_percentile(sorted, p);
}

CpuCostSummary summarize_cpu_cost(std::span<const double> update_ns, std::size_t joint_count) {
    if (joint_count == 0)
        throw std::invalid_argument("CPU cost per joint-sample needs at least one joint");
    std::vector<double> sorted(update_ns.begin(), update_ns.end());
    for (std::size_t i = 0; i < sorted.size(); ++i)
        if (!(sorted[i] >= 0.0))
            throw std::invalid_argument("update " + std::to_string(i) + " took " +
                                        std::to_string(sorted[i]) +
                                        " ns: expected a duration >= 0");
    std::sort(sorted.begin(), sorted.end());
    CpuCostSummary summary;
    summary.update_count = sorted.size();
    summary.joint_count = joint_count;
    if (sorted.empty()) return summary;
    summary.median_ns_per_update = sorted_percentile(sorted, 50.0);
    summary.p99_ns_per_update = sorted_percentile(sorted, 99.0);
    summary.max_ns_per_update = sorted.back();
    const double joints = static_cast<double>(joint_count);
    summary.median_ns_per_joint_sample = summary.median_ns_per_update / joints;
    summary.p99_ns_per_joint_sample = summary.p99_ns_per_update / joints;
    summary.max_ns_per_joint_sample = summary.max_ns_per_update / joints;
    return summary;
}

CpuCostSummary summarize_cpu_cost(std::span<const std::int64_t> update_ns,
                                  std::size_t joint_count) {
    std::vector<double> durations(update_ns.begin(), update_ns.end());
    return summarize_cpu_cost(std::span<const double>(durations), joint_count);
}

}  // namespace estbench
