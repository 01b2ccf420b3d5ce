#include "input/log_timing.hpp"

#include <algorithm>
#include <vector>

namespace estbench {

std::optional<double> median_time_step_s(const PositionLog& log) {
    const std::size_t n = log.time_s.size();
    if (n < 2) return std::nullopt;
    std::vector<double> steps(n - 1);
    for (std::size_t k = 1; k < n; ++k) steps[k - 1] = log.time_s[k] - log.time_s[k - 1];
    const std::size_t middle = steps.size() / 2;
    std::nth_element(steps.begin(), steps.begin() + middle, steps.end());
    const double upper = steps[middle];
    if (steps.size() % 2 == 1) return upper;
    const double lower = *std::max_element(steps.begin(), steps.begin() + middle);
    return lower + (upper - lower) / 2;
}

}  // namespace estbench
