// Strict reading of a scenario file's YAML: a node together with its file and key path, so
// that every error names the file, the line (YAML::Node::Mark) and the key, and says what was
// expected. Unknown keys are errors, never ignored.
#pragma once

#include "scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <vector>

namespace estbench {

class ScenarioNode {
public:
    ScenarioNode(std::filesystem::path file, YAML::Node node, std::string key, int line)
        : file_(std::move(file)), node_(std::move(node)), key_(std::move(key)), line_(line) {}

    // The document's root; `line` 1.
    static ScenarioNode root(std::filesystem::path file, YAML::Node node);

    const YAML::Node& yaml() const { return node_; }
    const std::string& key() const { return key_; }
    const std::filesystem::path& file() const { return file_; }
    int line() const { return line_; }  // 1-based; an absent key has its parent's line
    bool present() const { return node_.IsDefined() && !node_.IsNull(); }

    // "file:line: key"
    std::string where() const;
    [[noreturn]] void fail(const std::string& what) const;

    // A mapping's child (check present()), and a list's element.
    ScenarioNode child(const std::string& name) const;
    ScenarioNode required(const std::string& name) const;  // fails when missing
    ScenarioNode element(std::size_t index) const;
    std::size_t size() const { return node_.size(); }

    // Fails unless a mapping whose keys are all in `allowed`.
    void require_mapping(std::initializer_list<const char*> allowed) const;
    // Fails unless a list with `count` elements (0: any non-empty length).
    void require_list(std::size_t count = 0) const;
    // Fails when more than one of `keys` is present; returns how many are.
    int count_present(std::initializer_list<const char*> keys) const;

    std::string as_text() const;
    std::string as_identifier() const;  // [A-Za-z0-9_.-]+
    bool as_bool() const;
    double as_number() const;           // finite
    double as_positive_number() const;  // > 0
    double as_non_negative_number() const;  // >= 0
    // A list of exactly `count` finite numbers (count 0: any non-empty length).
    std::vector<double> as_numbers(std::size_t count) const;
    // One of `choices`.
    std::string as_choice(std::initializer_list<const char*> choices) const;

private:
    std::filesystem::path file_;
    YAML::Node node_;
    std::string key_;
    int line_;
};

}  // namespace estbench
