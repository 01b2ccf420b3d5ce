#include "trajectory/trajectory_scan.hpp"

#include "trajectory/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace estbench {

std::vector<JointExtremes> scan_trajectory(const ReferenceTrajectory& trajectory,
                                           double sample_rate_hz) {
    if (!(sample_rate_hz > 0.0) || !std::isfinite(sample_rate_hz))
        throw TrajectoryError("trajectory scan: sample rate must be positive and finite");
    const std::size_t n = trajectory.joint_count();
    std::vector<JointExtremes> extremes(n);
    for (auto& e : extremes) {
        e.min_q_rad = std::numeric_limits<double>::infinity();
        e.max_q_rad = -std::numeric_limits<double>::infinity();
    }
    std::vector<double> q(n), qd(n), qdd(n);
    const double duration_s = trajectory.duration_s();
    // A guard for every caller (the scenario readers bound duration and rate far below it): a
    // count past it would not end in reasonable time, or not fit a long long at all.
    constexpr double max_samples = 1e9;
    const double samples = std::floor(duration_s * sample_rate_hz);
    if (!(samples <= max_samples)) {
        char text[128];  // %g: to_string would print 1e93 Hz as 94 digits
        std::snprintf(text, sizeof text, "trajectory scan: %g s at %g Hz is more than 1e9 samples",
                      duration_s, sample_rate_hz);
        throw TrajectoryError(text);
    }
    const auto last = static_cast<long long>(samples);
    auto visit = [&](double t_s) {
        trajectory.evaluate(t_s, q.data(), qd.data(), qdd.data());
        for (std::size_t j = 0; j < n; ++j) {
            JointExtremes& e = extremes[j];
            e.min_q_rad = std::min(e.min_q_rad, q[j]);
            e.max_q_rad = std::max(e.max_q_rad, q[j]);
            if (std::abs(qd[j]) > e.peak_speed_rad_s) {
                e.peak_speed_rad_s = std::abs(qd[j]);
                e.peak_speed_time_s = t_s;
            }
            e.peak_acceleration_rad_s2 = std::max(e.peak_acceleration_rad_s2, std::abs(qdd[j]));
        }
    };
    for (long long k = 0; k <= last; ++k) visit(static_cast<double>(k) / sample_rate_hz);
    visit(duration_s);
    return extremes;
}

}  // namespace estbench
