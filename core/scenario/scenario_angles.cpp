#include "scenario/scenario_angles.hpp"

namespace estbench {

namespace {

// Which of the two unit spellings is present (fails on both).
std::optional<std::pair<ScenarioNode, bool>> angle_node(const ScenarioNode& parent,
                                                        const std::string& stem) {
    const std::string deg_key = stem + "_deg", rad_key = stem + "_rad";
    const ScenarioNode deg = parent.child(deg_key), rad = parent.child(rad_key);
    if (deg.present() && rad.present()) rad.fail("give either " + deg_key + " or " + rad_key + ", not both");
    if (deg.present()) return std::make_pair(deg, true);
    if (rad.present()) return std::make_pair(rad, false);
    return std::nullopt;
}

}  // namespace

std::optional<double> read_angle_rad(const ScenarioNode& parent, const std::string& stem) {
    const auto found = angle_node(parent, stem);
    if (!found) return std::nullopt;
    const double value = found->first.as_number();
    return found->second ? degrees_to_radians(value) : value;
}

std::optional<std::vector<double>> read_angles_rad(const ScenarioNode& parent, const std::string& stem,
                                                   std::size_t count) {
    const auto found = angle_node(parent, stem);
    if (!found) return std::nullopt;
    std::vector<double> values = found->first.as_numbers(count);
    if (found->second)
        for (double& v : values) v = degrees_to_radians(v);
    return values;
}

}  // namespace estbench
