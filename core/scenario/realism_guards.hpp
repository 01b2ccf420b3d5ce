// The realism guards of a scenario (docs/scenarios.md, "Realism guards"): a truth that a real
// Jaco2 could not produce is refused with the figures and the place in the file, unless the
// scenario says allow_unrealistic: true. The load-time guards are here and in the trajectory
// readers (move limits); the simulation-time guard runs in simulate_scenario.
#pragma once

#include "scenario/scenario.hpp"
#include "scenario/scenario_node.hpp"
#include "scenario/scenario_realism.hpp"

#include <optional>
#include <string>

namespace estbench {

// `realism:` (optional mapping) and `allow_unrealistic:` (optional bool) of the root.
ScenarioRealismBounds read_realism_bounds(const ScenarioNode& root);

// Fails at `mass_node` when the payload is heavier than the robot's rated payload.
void check_payload_rating(const ScenarioNode& mass_node, double mass_kg, const RobotDescription& robot,
                          const ScenarioRealismBounds& bounds);

// Fails at `node` when an end-effector position (m, base frame) is below the workspace floor.
// `what` names the point in the message ("the target", "the circle at u = 0.25").
void check_above_floor(const ScenarioNode& node, const Point3& position_m, const std::string& what,
                       const ScenarioRealismBounds& bounds);

// The simulation-time guard: the first of saturation beyond the allowed share, a speed above
// (1 + margin) x the limit, or tracking worse than the bound, as a message naming the figure,
// the time and the segment's place in the file; nullopt when realistic (or allowed).
std::optional<std::string> simulated_realism_violation(const Scenario& scenario, const ScenarioRealism& realism);

}  // namespace estbench
