// Strict reading of YAML mappings for the matrix file: every error names the file, the line
// and the key path, and says what was expected. Unknown keys are errors, never ignored.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

// A bad matrix file; what() reads "<file>:<line>: <key>: <what was expected>".
class MatrixError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Where a node is: the file and the key path inside it ("estimators[2].parameters.q").
class YamlPlace {
public:
    YamlPlace(std::filesystem::path file, YAML::Node node, std::string key)
        : file_(std::move(file)), node_(std::move(node)), key_(std::move(key)) {}

    const YAML::Node& node() const { return node_; }
    const std::string& key() const { return key_; }
    const std::filesystem::path& file() const { return file_; }
    int line() const;  // 1-based; 0 when unknown

    // "file:line: key"
    std::string where() const;
    [[noreturn]] void fail(const std::string& expected) const;

    // The child under `name` (may be undefined: check present()).
    YamlPlace child(const std::string& name) const;
    YamlPlace element(std::size_t index) const;
    bool present() const { return node_.IsDefined() && !node_.IsNull(); }

    // Fails unless the node is a mapping whose keys are all in `allowed`.
    void require_mapping(std::initializer_list<const char*> allowed) const;
    void require_sequence() const;
    // Fails when the mapping lacks `name`.
    YamlPlace required(const std::string& name) const;

    std::string as_string() const;
    std::string as_identifier() const;  // [A-Za-z0-9_.-]+: safe in file names and CSV cells
    double as_finite_number() const;
    double as_positive_number() const;
    std::uint64_t as_unsigned() const;
    // A number, or a list of numbers (each element checked).
    std::vector<double> as_number_or_list() const;

private:
    std::filesystem::path file_;
    YAML::Node node_;
    std::string key_;
};

}  // namespace estbench
