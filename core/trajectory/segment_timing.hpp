// How long a rest-to-rest minimum-jerk move between two joint configurations must take to stay
// within the joints' speed limits (and, optionally, an acceleration limit), and the check that
// a given duration does.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace estbench {

struct SegmentTimingPolicy {
    // Computed durations make the fastest joint reach this fraction of its speed limit, so a
    // tracking controller has headroom; in (0, 1].
    double speed_limit_fraction = 0.8;
    // Peak joint acceleration allowed in computed durations (rad/s^2); 0: no acceleration bound.
    double acceleration_limit_rad_s2 = 0.0;
    // Computed durations are rounded up to a multiple of this (s), and are at least this long.
    double rounding_s = 0.01;
};

// The shortest duration (s) of a minimum-jerk move from `from_rad` to `to_rad` under `policy`:
//   max over joints of 15/8 |dq| / (fraction * speed limit) and sqrt(10/sqrt(3) |dq| / a_max),
// rounded up. Throws TrajectoryError on size mismatch or a non-positive limit.
double shortest_segment_duration_s(const std::vector<double>& from_rad,
                                   const std::vector<double>& to_rad,
                                   const std::vector<double>& speed_limit_rad_s,
                                   const SegmentTimingPolicy& policy);

// The first joint whose peak speed 15/8 |dq| / duration exceeds its speed limit.
struct SpeedLimitViolation {
    std::size_t joint = 0;             // 0-based
    double peak_speed_rad_s = 0.0;
    double limit_rad_s = 0.0;
    double shortest_duration_s = 0.0;  // the duration at which this joint would be at its limit
};

std::optional<SpeedLimitViolation> find_speed_limit_violation(
    const std::vector<double>& from_rad, const std::vector<double>& to_rad, double duration_s,
    const std::vector<double>& speed_limit_rad_s);

}  // namespace estbench
