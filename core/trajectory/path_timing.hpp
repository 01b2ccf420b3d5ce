// The timing of a joint path (joint_path_trajectory.hpp): the shortest duration, and the ramp
// that goes with it, at which every joint stays within a fraction of its speed limit and within
// the acceleration limit; and the check of a duration the scenario gives. Peaks are measured
// on the finished trajectory (sampled at 1 kHz), not estimated, so what is promised is what the
// reference does.
#pragma once

#include "trajectory/joint_path_trajectory.hpp"

#include <cstddef>
#include <memory>
#include <vector>

namespace estbench {

struct PathLimits {
    std::vector<double> speed_limit_rad_s;  // per joint, > 0
    double speed_limit_fraction = 0.8;      // computed durations peak at this share of the limit
    double acceleration_limit_rad_s2 = 0.0; // 0: none
    double rounding_s = 0.01;               // computed durations are multiples of this
};

struct PathJointPeak {
    double peak_speed_rad_s = 0.0;
    double peak_acceleration_rad_s2 = 0.0;
};

struct PathTiming {
    std::shared_ptr<const JointPathTrajectory> trajectory;
    std::vector<PathJointPeak> peaks;  // per joint
};

// The shortest rounded duration at which some ramp keeps every joint within
// speed_limit_fraction of its speed limit and within the acceleration limit.
// Throws TrajectoryError on bad limits or when no duration up to 1000 s does.
PathTiming shortest_path_timing(const std::vector<std::vector<double>>& knots_q_rad, const PathLimits& limits);

// The ramp that best fits `duration_s` (lowest worst ratio of peak to limit, the speed limit
// taken whole), with the resulting peaks; the caller compares them with the limits.
PathTiming path_timing_for_duration(const std::vector<std::vector<double>>& knots_q_rad, double duration_s,
                                    const PathLimits& limits);

// Whether the peaks are within the limits (speed: fraction * limit).
bool path_within_limits(const PathTiming& timing, const PathLimits& limits, double speed_limit_fraction);

}  // namespace estbench
