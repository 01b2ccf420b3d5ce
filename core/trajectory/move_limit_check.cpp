#include "trajectory/move_limit_check.hpp"

#include "trajectory/minimum_jerk.hpp"
#include "trajectory/segment_timing.hpp"

#include <cmath>

namespace estbench {

MoveLimitCheck check_move_limits(const std::vector<double>& from_rad, const std::vector<double>& to_rad,
                                 double duration_s, const std::vector<double>& speed_limit_rad_s,
                                 double acceleration_limit_rad_s2, double rounding_s) {
    SegmentTimingPolicy at_the_limits;
    at_the_limits.speed_limit_fraction = 1.0;
    at_the_limits.acceleration_limit_rad_s2 = acceleration_limit_rad_s2;
    at_the_limits.rounding_s = rounding_s;
    MoveLimitCheck check;
    check.shortest_duration_s = shortest_segment_duration_s(from_rad, to_rad, speed_limit_rad_s, at_the_limits);
    // The relative slack keeps a duration computed by the same formula from failing on rounding.
    constexpr double kSlack = 1.0 + 1e-9;
    for (std::size_t j = 0; j < from_rad.size(); ++j) {
        const double distance = std::abs(to_rad[j] - from_rad[j]);
        JointLimitExcess e;
        e.joint = j;
        e.peak_speed_rad_s = kMinimumJerkPeakSpeedFactor * distance / duration_s;
        e.speed_limit_rad_s = speed_limit_rad_s[j];
        e.peak_acceleration_rad_s2 = kMinimumJerkPeakAccelerationFactor * distance / (duration_s * duration_s);
        e.acceleration_limit_rad_s2 = acceleration_limit_rad_s2;
        e.over_speed = e.peak_speed_rad_s > kSlack * e.speed_limit_rad_s;
        e.over_acceleration =
            acceleration_limit_rad_s2 > 0.0 && e.peak_acceleration_rad_s2 > kSlack * acceleration_limit_rad_s2;
        if (e.over_speed || e.over_acceleration) check.violations.push_back(e);
    }
    return check;
}

}  // namespace estbench
