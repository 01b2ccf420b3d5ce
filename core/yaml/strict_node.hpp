// Strict reading of YAML files: a node together with its file, its key path and its line, so
// that every error reads "file:line: key: what was expected". Unknown and repeated keys are
// errors, never ignored. Each reader (scenario, sensor, matrix, tuning) keeps its own error
// type: a node carries the function that throws it, and hands it down to its children.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

// Thrown by nodes made without a reader's own error type.
class YamlError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws the reader's error with the whole message ("file:line: key: what").
using YamlRaise = void (*)(const std::string& message);

// "file:line: key: what" (no ":line" when the line is 0, "(top level)" for an empty key): the
// one error format of every YAML file estbench reads.
std::string yaml_error_text(const std::filesystem::path& file, int line, const std::string& key,
                            const std::string& what);

// Parses a whole file; a file that does not exist is reported with its resolved (absolute)
// path, bad YAML with its line. `kind` names the file in messages ("scenario", "matrix").
YAML::Node load_yaml_file(const std::filesystem::path& file, const std::string& kind, YamlRaise raise);
// Parses text already read from `file` (the matrix hashes its bytes first).
YAML::Node load_yaml_text(const std::string& text, const std::filesystem::path& file, YamlRaise raise);

class StrictNode {
public:
    // `line` is 1-based; 0 when unknown. An absent child keeps its parent's line.
    StrictNode(std::filesystem::path file, YAML::Node node, std::string key, int line,
               YamlRaise raise);
    // The document's root.
    static StrictNode root(std::filesystem::path file, YAML::Node node, YamlRaise raise);

    const YAML::Node& yaml() const { return node_; }
    const std::string& key() const { return key_; }
    const std::filesystem::path& file() const { return file_; }
    int line() const { return line_; }
    YamlRaise raise() const { return raise_; }
    bool present() const { return node_.IsDefined() && !node_.IsNull(); }
    std::size_t size() const { return node_.size(); }

    std::string where() const;  // "file:line: key"
    [[noreturn]] void fail(const std::string& what) const;

    // A mapping's child (check present()), a required child, a list's element.
    StrictNode child(const std::string& name) const;
    StrictNode required(const std::string& name) const;
    StrictNode element(std::size_t index) const;
    // The key and the value of every entry of a mapping, in file order (keys checked by
    // as_identifier by the caller); the value's key path is key.name.
    struct Entry;
    std::vector<Entry> entries() const;

    // Fails unless a mapping whose keys are all in `allowed`, each at most once.
    void require_mapping(std::initializer_list<const char*> allowed) const;
    // Fails unless a list with `count` elements (0: any non-empty length).
    void require_list(std::size_t count = 0) const;
    // Fails unless a list (empty allowed).
    void require_sequence() const;
    // Fails when more than one of `keys` is present; returns how many are.
    int count_present(std::initializer_list<const char*> keys) const;

    bool is_word(const char* word) const { return node_.IsScalar() && node_.Scalar() == word; }
    std::string describe() const;  // "'text'", "a list", "a mapping" or "nothing"

    std::string as_text() const;
    std::string as_identifier() const;  // [A-Za-z0-9_.-]+: safe in file names and CSV cells
    bool as_bool() const;
    double as_number() const;               // finite
    std::optional<double> number_if_any() const;  // a finite number, or nothing (no error)
    double as_positive_number() const;      // > 0
    double as_non_negative_number() const;  // >= 0
    std::uint64_t as_unsigned() const;      // a whole number >= 0
    // A list of exactly `count` finite numbers (count 0: any non-empty length).
    std::vector<double> as_numbers(std::size_t count) const;
    // A number, or a non-empty list of numbers.
    std::vector<double> as_number_or_list() const;
    std::string as_choice(std::initializer_list<const char*> choices) const;

private:
    std::filesystem::path file_;
    YAML::Node node_;
    std::string key_;
    int line_;
    YamlRaise raise_;
};

struct StrictNode::Entry {
    StrictNode name;   // the key itself (its text via as_identifier)
    StrictNode value;
};

}  // namespace estbench
