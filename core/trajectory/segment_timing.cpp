#include "trajectory/segment_timing.hpp"

#include "trajectory/minimum_jerk.hpp"
#include "trajectory/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace estbench {

namespace {

void check_sizes(const std::vector<double>& from, const std::vector<double>& to,
                 const std::vector<double>& limits) {
    if (from.size() != to.size() || from.size() != limits.size())
        throw TrajectoryError("segment timing: " + std::to_string(from.size()) + " start, " +
                              std::to_string(to.size()) + " target and " +
                              std::to_string(limits.size()) + " speed-limit values");
    for (std::size_t j = 0; j < limits.size(); ++j)
        if (!(limits[j] > 0.0))
            throw TrajectoryError("segment timing: joint " + std::to_string(j + 1) +
                                  " has no positive speed limit");
}

}  // namespace

double shortest_segment_duration_s(const std::vector<double>& from_rad,
                                   const std::vector<double>& to_rad,
                                   const std::vector<double>& speed_limit_rad_s,
                                   const SegmentTimingPolicy& policy) {
    check_sizes(from_rad, to_rad, speed_limit_rad_s);
    if (!(policy.speed_limit_fraction > 0.0 && policy.speed_limit_fraction <= 1.0))
        throw TrajectoryError("segment timing: speed-limit fraction must be in (0, 1]");
    if (!(policy.rounding_s > 0.0)) throw TrajectoryError("segment timing: rounding must be > 0");
    double duration_s = 0.0;
    for (std::size_t j = 0; j < from_rad.size(); ++j) {
        const double distance = std::abs(to_rad[j] - from_rad[j]);
        duration_s = std::max(duration_s, kMinimumJerkPeakSpeedFactor * distance /
                                              (policy.speed_limit_fraction * speed_limit_rad_s[j]));
        if (policy.acceleration_limit_rad_s2 > 0.0)
            duration_s = std::max(duration_s, std::sqrt(kMinimumJerkPeakAccelerationFactor *
                                                        distance / policy.acceleration_limit_rad_s2));
    }
    const double steps = std::max(1.0, std::ceil(duration_s / policy.rounding_s));
    return steps * policy.rounding_s;
}

std::optional<SpeedLimitViolation> find_speed_limit_violation(
    const std::vector<double>& from_rad, const std::vector<double>& to_rad, double duration_s,
    const std::vector<double>& speed_limit_rad_s) {
    check_sizes(from_rad, to_rad, speed_limit_rad_s);
    for (std::size_t j = 0; j < from_rad.size(); ++j) {
        const double distance = std::abs(to_rad[j] - from_rad[j]);
        const double peak_rad_s = kMinimumJerkPeakSpeedFactor * distance / duration_s;
        if (peak_rad_s > speed_limit_rad_s[j]) {
            SpeedLimitViolation v;
            v.joint = j;
            v.peak_speed_rad_s = peak_rad_s;
            v.limit_rad_s = speed_limit_rad_s[j];
            v.shortest_duration_s = kMinimumJerkPeakSpeedFactor * distance / speed_limit_rad_s[j];
            return v;
        }
    }
    return std::nullopt;
}

}  // namespace estbench
