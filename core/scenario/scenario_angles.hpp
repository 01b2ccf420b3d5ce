// Angles in scenario files: each angle key says its unit in its name (`phase_deg` or
// `phase_rad`), and one of the two may be given.
#pragma once

#include "scenario/scenario_node.hpp"

#include <optional>
#include <string>
#include <vector>

namespace estbench {

inline constexpr double kPi = 3.141592653589793;
inline double degrees_to_radians(double deg) { return deg * kPi / 180.0; }
inline double radians_to_degrees(double rad) { return rad * 180.0 / kPi; }

// The angle under `<stem>_deg` or `<stem>_rad` in `parent`, in radians; nullopt when neither is
// present; fails when both are.
std::optional<double> read_angle_rad(const ScenarioNode& parent, const std::string& stem);

// The list of `count` angles under `<stem>_deg` or `<stem>_rad`, in radians.
std::optional<std::vector<double>> read_angles_rad(const ScenarioNode& parent, const std::string& stem,
                                                   std::size_t count);

}  // namespace estbench
