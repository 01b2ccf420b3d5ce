// Input checks and small helpers shared by the causal estimators savitzky_golay,
// alpha_beta_gamma, butterworth_difference and levant_differentiator (header-only, public SDK only).
#pragma once

#include <estbench/estimator.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace estbench::causal {

inline std::string number(double value) {
    std::ostringstream text;
    text.precision(17);
    text << value;
    return text.str();
}

// Throws with a message naming the estimator, the joint and the time: a timestamp that is not
// finite or does not increase, or a position that is not finite.
inline void check_sample(const char* id, const Sample& sample, bool started,
                         double previous_time_s) {
    if (!std::isfinite(sample.time_s))
        throw std::invalid_argument(std::string(id) + ": the timestamp is not finite");
    if (started && !(sample.time_s > previous_time_s))
        throw std::invalid_argument(std::string(id) + ": timestamps must strictly increase: t = " +
                                    number(sample.time_s) + " s after " +
                                    number(previous_time_s) + " s");
    for (std::size_t c = 0; c < sample.position_rad.size(); ++c)
        if (!std::isfinite(sample.position_rad[c]))
            throw std::invalid_argument(std::string(id) + ": the position of joint " +
                                        std::to_string(c + 1) + " is not finite at t = " +
                                        number(sample.time_s) + " s");
}

// The nominal period, checked: estimators that design a filter for it need it positive.
inline double nominal_period(const char* id, const Setup& setup) {
    const double period_s = setup.nominal_period_s();
    if (!(period_s > 0.0) || !std::isfinite(period_s))
        throw std::invalid_argument(std::string(id) + ": the nominal period must be positive, got " +
                                    number(period_s) + " s");
    return period_s;
}

}  // namespace estbench::causal
