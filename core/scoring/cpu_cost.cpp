#include "scoring/cpu_cost.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

namespace {

// The p-th percentile (linear between closest ranks) of values, by selection instead of a full
// sort: the elements at ranks floor(h) and floor(h) + 1 are those a sorted copy would hold
// there, so the answer is the sorted one. Reorders `values`.
double selected_percentile(std::vector<double>& values, double p) {
    if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
    const double h = static_cast<double>(values.size() - 1) * p / 100.0;
    const auto below = static_cast<std::size_t>(std::floor(h));
    const auto at = values.begin() + static_cast<std::ptrdiff_t>(std::min(below, values.size() - 1));
    std::nth_element(values.begin(), at, values.end());
    if (below + 1 >= values.size()) return *at;
    const double low = *at;
    const double high = *std::min_element(at + 1, values.end());
    return low + (h - static_cast<double>(below)) * (high - low);
}

void check_percentile(double p) {
    if (!(p >= 0.0 && p <= 100.0))
        throw std::invalid_argument("percentile " + std::to_string(p) +
                                    ": expected a number in [0, 100]");
}

}  // namespace

double percentile(std::span<const double> values, double p) {
    check_percentile(p);
    std::vector<double> copy(values.begin(), values.end());
    if (std::any_of(copy.begin(), copy.end(), [](double v) { return std::isnan(v); }))
        throw std::invalid_argument("percentile of values that include NaN");
    return selected_percentile(copy, p);
}

namespace {

CpuCostSummary summarize(std::vector<double> durations_ns, std::size_t joint_count) {
    if (joint_count == 0)
        throw std::invalid_argument("CPU cost per joint-sample needs at least one joint");
    for (std::size_t i = 0; i < durations_ns.size(); ++i)
        if (!(durations_ns[i] >= 0.0))
            throw std::invalid_argument("update " + std::to_string(i) + " took " +
                                        std::to_string(durations_ns[i]) +
                                        " ns: expected a duration >= 0");
    CpuCostSummary summary;
    summary.update_count = durations_ns.size();
    summary.joint_count = joint_count;
    if (durations_ns.empty()) return summary;
    summary.max_ns_per_update = *std::max_element(durations_ns.begin(), durations_ns.end());
    summary.median_ns_per_update = selected_percentile(durations_ns, 50.0);
    summary.p99_ns_per_update = selected_percentile(durations_ns, 99.0);
    const double joints = static_cast<double>(joint_count);
    summary.median_ns_per_joint_sample = summary.median_ns_per_update / joints;
    summary.p99_ns_per_joint_sample = summary.p99_ns_per_update / joints;
    summary.max_ns_per_joint_sample = summary.max_ns_per_update / joints;
    return summary;
}

}  // namespace

CpuCostSummary summarize_cpu_cost(std::span<const double> update_ns, std::size_t joint_count) {
    return summarize(std::vector<double>(update_ns.begin(), update_ns.end()), joint_count);
}

CpuCostSummary summarize_cpu_cost(std::span<const std::int64_t> update_ns,
                                  std::size_t joint_count) {
    return summarize(std::vector<double>(update_ns.begin(), update_ns.end()), joint_count);
}

}  // namespace estbench
