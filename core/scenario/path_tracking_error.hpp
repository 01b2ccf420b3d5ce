// How far the simulated hand strays from a Cartesian path: for every path segment of a
// scenario, the largest distance between the end-effector position of the simulated truth and
// the curve's point at the same instant (the commanded point, not the nearest one on the
// curve, so lag counts), over the truth's reports inside the segment. Also the same for the
// reference joint angles, which isolates the IK knots' and the spline's own error.
#pragma once

#include "scenario/scenario.hpp"

#include <string>
#include <vector>

namespace estbench {

struct PathTrackingError {
    std::string segment;               // the segment's name
    std::string kind;                  // circle, figure_eight, through
    double max_truth_error_m = 0.0;    // simulated hand vs curve
    double max_reference_error_m = 0.0;  // reference joints' hand vs curve
    double min_hand_speed_m_s = 0.0;   // slowest simulated hand speed inside the segment's cruise
};

// One entry per Cartesian path segment (none for a scenario without paths).
std::vector<PathTrackingError> path_tracking_errors(const Scenario& scenario, const KinematicSeries& truth);

}  // namespace estbench
