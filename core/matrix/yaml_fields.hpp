// Strict reading of YAML mappings for the matrix file: the strict YAML node
// (yaml/strict_node.hpp) whose errors are MatrixErrors, under the names the matrix and tuning
// readers use. Every error reads "<file>:<line>: <key>: <what was expected>".
#pragma once

#include "yaml/strict_node.hpp"

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

// A bad matrix file; what() reads "<file>:<line>: <key>: <what was expected>".
class MatrixError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws MatrixError(message): the raise function of every matrix node.
[[noreturn]] void raise_matrix_error(const std::string& message);

// Where a node is: the file and the key path inside it ("estimators[2].parameters.q").
class YamlPlace : public StrictNode {
public:
    YamlPlace(std::filesystem::path file, YAML::Node node, std::string key);
    YamlPlace(StrictNode node) : StrictNode(std::move(node)) {}  // NOLINT: same node, same place

    const YAML::Node& node() const { return yaml(); }

    YamlPlace child(const std::string& name) const { return StrictNode::child(name); }
    YamlPlace element(std::size_t index) const { return StrictNode::element(index); }
    YamlPlace required(const std::string& name) const { return StrictNode::required(name); }

    std::string as_string() const { return as_text(); }
    double as_finite_number() const { return as_number(); }
    // The matrix's wording ("expected a positive number"), which its users and tests know.
    double as_positive_number() const {
        const double value = as_number();
        if (!(value > 0.0)) fail("expected a positive number, got '" + yaml().Scalar() + "'");
        return value;
    }
};

// Seeds as a list [1, 5, 9] (no repeats) or a mapping {count: N, first: S} (S, S+1, ...;
// first defaults to 1; 1 to 100000 seeds): the matrix's `seeds` and the tuning's seed keys.
std::vector<std::uint64_t> read_seed_list(const YamlPlace& place);

}  // namespace estbench
