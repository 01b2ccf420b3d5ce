// `estbench simulate --plan`: a scenario's segments as Markdown -- each joint move, dwell and
// Cartesian path with its place in the file, its timing, the joint targets it ends at (what
// inverse kinematics chose) and its reference's peak joint speeds against the limits. Paths
// add their curve length, IK knots, largest knot-to-knot joint step and ramp time.
#pragma once

#include "scenario/scenario.hpp"

#include <string>

namespace estbench {

std::string scenario_plan_markdown(const Scenario& scenario);

}  // namespace estbench
