#include "input/log_timing.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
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
    double median = upper;
    if (steps.size() % 2 == 0) {
        const double lower = *std::max_element(steps.begin(), steps.begin() + middle);
        median = lower + (upper - lower) / 2;
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", median);
    return std::strtod(text, nullptr);
}

}  // namespace estbench
