// Analytic truth for the sensor and scoring tests: per joint q = offset + A sin(2 pi f t + phi),
// reported at t_i = i / rate_hz exactly (as the simulation reports), with exact qd and qdd.
#pragma once

#include "series/kinematic_series.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

namespace estbench::testing {

struct Sine {
    double amplitude_rad = 1.0;
    double frequency_hz = 1.0;
    double phase_rad = 0.0;
    double offset_rad = 0.0;

    // derivative_order 0: q, 1: qd, 2: qdd, 3: jerk, 4: snap.
    double at(double t_s, int derivative_order = 0) const {
        const double w = 2.0 * std::numbers::pi * frequency_hz;
        // Whole cycles removed first: 2 pi f t for t of tens of seconds would carry a rounding
        // error of ~1e-14 rad, which the truth's derivatives would then show.
        const double cycles = frequency_hz * t_s;
        const double x = 2.0 * std::numbers::pi * (cycles - std::floor(cycles)) + phase_rad;
        const double scale = amplitude_rad * std::pow(w, derivative_order);
        double value = 0.0;
        switch (derivative_order % 4) {
            case 0: value = scale * std::sin(x); break;
            case 1: value = scale * std::cos(x); break;
            case 2: value = -scale * std::sin(x); break;
            default: value = -scale * std::cos(x); break;
        }
        return derivative_order == 0 ? value + offset_rad : value;
    }
};

inline KinematicSeries sine_truth(const std::vector<Sine>& joints, double rate_hz,
                                  double duration_s) {
    KinematicSeries truth;
    const std::size_t n = joints.size();
    for (std::size_t j = 0; j < n; ++j) truth.joint_names.push_back("q" + std::to_string(j + 1));
    truth.position_rad.joint_count = truth.velocity_rad_s.joint_count =
        truth.acceleration_rad_s2.joint_count = n;
    const auto reports = static_cast<std::size_t>(std::llround(duration_s * rate_hz)) + 1;
    for (std::size_t i = 0; i < reports; ++i) {
        const double t = static_cast<double>(i) / rate_hz;
        truth.time_s.push_back(t);
        for (const Sine& s : joints) {
            truth.position_rad.data.push_back(s.at(t, 0));
            truth.velocity_rad_s.data.push_back(s.at(t, 1));
            truth.acceleration_rad_s2.data.push_back(s.at(t, 2));
        }
    }
    return truth;
}

// Six joints with different amplitudes, frequencies and phases.
inline std::vector<Sine> six_sines() {
    return {{1.0, 1.0, 0.0, 0.0}, {0.5, 0.7, 0.3, 0.2},  {0.8, 0.4, 1.1, -0.5},
            {1.2, 1.3, 2.0, 1.0}, {0.3, 0.9, -0.7, 0.0}, {0.6, 0.5, 0.4, -1.5}};
}

// The log as bytes: times, positions and missed counts, for same-bytes comparisons.
inline std::string log_bytes(const PositionLog& log) {
    std::string bytes;
    const auto append = [&](const void* data, std::size_t size) {
        bytes.append(static_cast<const char*>(data), size);
    };
    append(log.time_s.data(), log.time_s.size() * sizeof(double));
    append(log.position_rad.data.data(), log.position_rad.data.size() * sizeof(double));
    append(log.missed_samples.data(), log.missed_samples.size() * sizeof(std::uint32_t));
    return bytes;
}

}  // namespace estbench::testing
