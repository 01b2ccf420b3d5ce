// The check of a move whose duration the scenario gives, against every joint's speed limit and
// the acceleration limit: every joint that would exceed either, and the one duration that
// satisfies all of them (so a user fixes a too-fast move in one edit, not one joint at a time).
#pragma once

#include <cstddef>
#include <vector>

namespace estbench {

struct JointLimitExcess {
    std::size_t joint = 0;                    // 0-based
    double peak_speed_rad_s = 0.0;
    double speed_limit_rad_s = 0.0;
    double peak_acceleration_rad_s2 = 0.0;
    double acceleration_limit_rad_s2 = 0.0;   // 0: no acceleration bound
    bool over_speed = false;
    bool over_acceleration = false;
};

struct MoveLimitCheck {
    std::vector<JointLimitExcess> violations;  // empty: within every limit
    double shortest_duration_s = 0.0;          // satisfies all joints' limits, rounded up
};

// For a rest-to-rest minimum-jerk move from `from_rad` to `to_rad` over `duration_s`: joint j
// peaks at 15/8 |dq_j| / T in speed and 10/sqrt(3) |dq_j| / T^2 in acceleration. The shortest
// duration is max_j max(15/8 |dq_j| / v_j, sqrt(10/sqrt(3) |dq_j| / a)) rounded up to
// rounding_s. Throws TrajectoryError on size mismatch or a non-positive limit.
MoveLimitCheck check_move_limits(const std::vector<double>& from_rad, const std::vector<double>& to_rad,
                                 double duration_s, const std::vector<double>& speed_limit_rad_s,
                                 double acceleration_limit_rad_s2, double rounding_s);

}  // namespace estbench
