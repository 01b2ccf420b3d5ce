// Helpers shared by the tests of the causal estimators beyond the paper (savitzky_golay,
// alpha_beta_gamma, butterworth_difference, levant_differentiator).
#pragma once

#include "estimators/plugin_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace estbench::test {

// Running the plugin fails with a PluginError whose message contains `fragment`.
inline void expect_plugin_error(const std::string& id, const Signal& signal,
                                const RunOptions& options, const std::string& fragment) {
    try {
        run_plugin(id, signal, options);
        ADD_FAILURE() << id << ": expected an error containing '" << fragment << "'";
    } catch (const PluginError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

// Non-increasing timestamps and non-finite positions are refused with the joint and time named.
inline void expect_rejects_bad_samples(const std::string& id, const RunOptions& options) {
    const auto line = [](double t) { return 0.1 + t; };
    expect_plugin_error(id, sample_signal({0.0, 0.02, 0.02}, line), options, "strictly increase");
    Signal nan = sample_signal({0.0, 0.02, 0.04}, line);
    nan.position_rad[0][2] = std::nan("");
    expect_plugin_error(id, nan, options, "joint 1 is not finite");
}

// The total variation sum |x_k - x_{k-1}| over samples [from, to).
inline double total_variation(const std::vector<double>& x, std::size_t from, std::size_t to) {
    double sum = 0.0;
    for (std::size_t k = from + 1; k < to; ++k) sum += std::fabs(x[k] - x[k - 1]);
    return sum;
}

// RMS of estimate - truth(t) over samples [from, end).
inline double rms_error(const std::vector<double>& estimate, const std::vector<double>& time_s,
                        const std::function<double(double)>& truth, std::size_t from) {
    double sum = 0.0;
    for (std::size_t k = from; k < estimate.size(); ++k) {
        const double e = estimate[k] - truth(time_s[k]);
        sum += e * e;
    }
    return std::sqrt(sum / static_cast<double>(estimate.size() - from));
}

// A sine of amplitude 1 rad at omega rad/s, with its derivatives.
struct Sine {
    double omega = 3.0, phase = 0.4;
    double position(double t) const { return std::sin(omega * t + phase); }
    double velocity(double t) const { return omega * std::cos(omega * t + phase); }
    double acceleration(double t) const { return -omega * omega * std::sin(omega * t + phase); }
};

// sine + uniform noise on [-bound, bound] at the given times.
inline Signal noisy_sine(const Sine& sine, const std::vector<double>& times, double bound,
                         std::uint64_t seed) {
    UniformNoise noise(bound, seed);
    return sample_signal(times, [&](double t) { return sine.position(t) + noise(); });
}

}  // namespace estbench::test
