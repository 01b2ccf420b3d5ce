// Extremes of a reference trajectory found by sampling it densely: used to check oscillations
// (sinusoids, chirps) against joint position and speed limits, where no closed form covers the
// ramps, and to report how hard a scenario drives the arm.
#pragma once

#include "trajectory/reference_trajectory.hpp"

#include <cstddef>
#include <vector>

namespace estbench {

struct JointExtremes {
    double min_q_rad = 0.0;
    double max_q_rad = 0.0;
    double peak_speed_rad_s = 0.0;          // max |qd|
    double peak_speed_time_s = 0.0;         // when it occurs
    double peak_acceleration_rad_s2 = 0.0;  // max |qdd|
};

// Samples t = k / sample_rate_hz for k = 0 .. floor(duration * rate), and t = duration.
// One entry per joint. Throws TrajectoryError if sample_rate_hz <= 0.
std::vector<JointExtremes> scan_trajectory(const ReferenceTrajectory& trajectory,
                                           double sample_rate_hz);

}  // namespace estbench
