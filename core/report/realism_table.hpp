// The realism table: how hard each scenario drives the arm, against the Jaco2's limits, as
// Markdown (docs/scenarios.md and the README carry it). `estbench simulate --summary` prints it.
#pragma once

#include "scenario/scenario_realism.hpp"

#include <string>
#include <vector>

namespace estbench {

// One row per scenario and joint: peak |qd| against the speed limit (deg/s, %), peak |qdd|
// (deg/s^2), peak |torque| against the actuator's peak torque (N·m, %), time saturated (%),
// followed by one line per scenario with its duration, tracking error and simulation time.
std::string realism_markdown_table(const std::vector<ScenarioRealism>& scenarios);

}  // namespace estbench
