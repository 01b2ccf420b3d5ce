#include "scenario/truth_rate.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace estbench {

double dense_truth_rate_hz(double sample_rate_hz, double minimum_truth_rate_hz) {
    if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz) || !(minimum_truth_rate_hz > 0.0) ||
        !std::isfinite(minimum_truth_rate_hz))
        throw std::invalid_argument("truth rate: rates must be positive and finite");
    // The 1e-9 keeps 10000 / 50 = 200 from rounding up to 201 when the division is inexact.
    const double multiple = std::max(1.0, std::ceil(minimum_truth_rate_hz / sample_rate_hz - 1e-9));
    return multiple * sample_rate_hz;
}

}  // namespace estbench
