// Hand-made estimator outputs for the scoring tests: velocity and acceleration of each joint
// given as functions of (joint, sample index, time).
#pragma once

#include "series/kinematic_series.hpp"

#include <functional>
#include <vector>

namespace estbench::testing {

using EstimateFunction = std::function<double(std::size_t joint, std::size_t k, double t_s)>;

inline KinematicSeries synthetic_estimates(const std::vector<double>& times_s, std::size_t joints,
                                           const EstimateFunction& velocity,
                                           const EstimateFunction& acceleration) {
    KinematicSeries estimates;
    estimates.time_s = times_s;
    estimates.position_rad.joint_count = estimates.velocity_rad_s.joint_count =
        estimates.acceleration_rad_s2.joint_count = joints;
    for (std::size_t k = 0; k < times_s.size(); ++k)
        for (std::size_t j = 0; j < joints; ++j) {
            estimates.position_rad.data.push_back(0.0);
            estimates.velocity_rad_s.data.push_back(velocity(j, k, times_s[k]));
            estimates.acceleration_rad_s2.data.push_back(acceleration(j, k, times_s[k]));
        }
    return estimates;
}

// t_k = k / rate_hz for k = first .. while t_k <= end_s.
inline std::vector<double> sample_times(double rate_hz, double end_s, std::size_t first = 0) {
    std::vector<double> times;
    for (std::size_t k = first; static_cast<double>(k) / rate_hz <= end_s + 1e-12; ++k)
        times.push_back(static_cast<double>(k) / rate_hz);
    return times;
}

}  // namespace estbench::testing
