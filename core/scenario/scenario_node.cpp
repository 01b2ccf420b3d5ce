#include "scenario/scenario_node.hpp"

namespace estbench {

void raise_scenario_error(const std::string& message) { throw ScenarioError(message); }

}  // namespace estbench
