#include "input/log_timing.hpp"

#include <algorithm>
#include <cmath>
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
    // Each time carries an error of up to half an ulp, so a difference of two is off by up to
    // about 2 ulp of the largest time; keep only the decimal digits above twice that.
    const double largest = std::max(std::fabs(log.time_s.front()), std::fabs(log.time_s.back()));
    const double resolution = 4.0 * (std::nextafter(largest, HUGE_VAL) - largest);
    const int digits = resolution > 0.0
                           ? std::clamp(static_cast<int>(std::floor(std::log10(median / resolution))),
                                        1, 15)
                           : 15;
    char text[40];
    std::snprintf(text, sizeof text, "%.*g", digits, median);
    return std::strtod(text, nullptr);
}

}  // namespace estbench
