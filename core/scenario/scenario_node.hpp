// Strict reading of a scenario file's YAML: the strict YAML node (yaml/strict_node.hpp) whose
// errors are ScenarioErrors ("file:line: key: what was expected"). Unknown keys are errors.
#pragma once

#include "scenario/scenario.hpp"
#include "yaml/strict_node.hpp"

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <filesystem>
#include <string>

namespace estbench {

// Throws ScenarioError(message): the raise function of every scenario node.
[[noreturn]] void raise_scenario_error(const std::string& message);

class ScenarioNode : public StrictNode {
public:
    ScenarioNode(std::filesystem::path file, YAML::Node node, std::string key, int line)
        : StrictNode(std::move(file), std::move(node), std::move(key), line, raise_scenario_error) {}
    ScenarioNode(StrictNode node) : StrictNode(std::move(node)) {}  // NOLINT: same node, same place

    // The document's root; `line` 1.
    static ScenarioNode root(std::filesystem::path file, YAML::Node node) {
        return StrictNode::root(std::move(file), std::move(node), raise_scenario_error);
    }

    // The same navigation as StrictNode, keeping the scenario type.
    ScenarioNode child(const std::string& name) const { return StrictNode::child(name); }
    ScenarioNode required(const std::string& name) const { return StrictNode::required(name); }
    ScenarioNode element(std::size_t index) const { return StrictNode::element(index); }
};

}  // namespace estbench
