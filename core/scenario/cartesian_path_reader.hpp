// A waypoint with `curve:` -- the end effector along a circle, a figure-eight or a smooth
// curve through via points, without stopping (docs/scenarios.md, "Cartesian paths"). The hand
// keeps one orientation along the curve. Inverse kinematics is solved at knots every 5 mm of
// arc (16 to 1001 knots), each started from the previous knot's solution so that the joints
// follow one IK branch; a jump between knots is refused. The joints then follow a cubic
// spline through the knots, timed so that every joint stays within its limits. When the hand
// is not already at the curve's start, a joint move there (named <name>_approach) comes first.
#pragma once

#include "robot/robot_description.hpp"
#include "scenario/motion_builder.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scenario_node.hpp"
#include "sim/simulation.hpp"
#include "trajectory/segment_timing.hpp"

#include <string>
#include <vector>

namespace estbench {

struct PathReadingContext {
    ArmKinematics& kinematics;                 // the robot's, shared with the other waypoints
    const SegmentTimingPolicy& policy;         // speed fraction, acceleration limit, rounding
    const std::vector<double>& speed_limits_rad_s;
    const ScenarioRealismBounds& realism;
};

// `waypoint` holds `curve:`; `name` is the waypoint's name. Appends to `builder`; fails
// (ScenarioError) with the file, line and key on a bad curve, a point the arm cannot reach or
// that lies below the workspace floor, an IK branch change, or a given duration_s too short
// for the joints' limits (naming every joint and the duration that satisfies all).
void read_cartesian_path(const ScenarioNode& waypoint, const std::string& name, const PathReadingContext& context,
                         MotionBuilder& builder);

// The largest joint change (rad) between neighbouring knots above which the path is refused as
// an IK branch change: 20°, while 5 mm of arc moves no Jaco2 joint by more than ~2° away from
// singularities.
inline constexpr double kLargestKnotStepRad = 0.35;

}  // namespace estbench
