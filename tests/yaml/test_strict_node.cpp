// The strict YAML node: one error format "file:line: key: what was expected" for every reader,
// each reader's own error type, and a missing file named with its resolved path.
#include "yaml/strict_node.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>

namespace estbench {
namespace {

class ReaderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};
[[noreturn]] void raise_reader_error(const std::string& message) { throw ReaderError(message); }

StrictNode root_of(const std::string& text) {
    return StrictNode::root("f.yaml", YAML::Load(text), raise_reader_error);
}

std::string error_of(const std::function<void()>& read) {
    try {
        read();
    } catch (const ReaderError& e) {
        return e.what();
    }
    return "";
}

TEST(StrictNode, ErrorsReadFileLineKeyWhat) {
    const StrictNode root = root_of("name: a\nlimits:\n  timeout_s: -3\n  memory: 4\n");
    EXPECT_EQ(error_of([&] { root.child("limits").child("timeout_s").as_positive_number(); }),
              "f.yaml:3: limits.timeout_s: expected a number > 0, got '-3'");
    EXPECT_EQ(error_of([&] { root.child("limits").require_mapping({"timeout_s"}); }),
              "f.yaml:4: limits.memory: unknown key (expected one of: timeout_s)");
    EXPECT_EQ(error_of([&] { root.required("seeds"); }), "f.yaml:1: seeds: missing: this key is required");
    EXPECT_EQ(error_of([&] { root.child("name").as_numbers(2); }), "f.yaml:1: name: expected a list, got 'a'");
    EXPECT_EQ(yaml_error_text("f.yaml", 0, "", "x"), "f.yaml: (top level): x");
}

TEST(StrictNode, RepeatedKeysAndListsArePlaced) {
    EXPECT_EQ(error_of([] { root_of("a: 1\nb: 2\na: 3\n").require_mapping({"a", "b"}); }),
              "f.yaml:3: a: given twice");
    EXPECT_EQ(error_of([] { root_of("r: [1, x]\n").child("r").as_number_or_list(); }),
              "f.yaml:1: r[1]: expected a finite number, got 'x'");
    EXPECT_EQ(error_of([] { root_of("m: {a: 1, a: 2}\n").child("m").entries(); }), "f.yaml:1: m.a: given twice");
    const auto entries = root_of("s:\n  p: 1\n  q: 2\n").child("s").entries();
    ASSERT_EQ(entries.size(), 2u);
    EXPECT_EQ(entries[1].name.as_identifier(), "q");
    EXPECT_EQ(entries[1].value.key(), "s.q");
    EXPECT_EQ(entries[1].value.line(), 3);
}

TEST(StrictNode, ValuesAreReadStrictly) {
    const StrictNode root = root_of("n: 1.5\nu: 7\nb: yes\nc: log\nbad: 1.5x\n");
    EXPECT_EQ(root.child("n").as_number(), 1.5);
    EXPECT_EQ(root.child("u").as_unsigned(), 7u);
    EXPECT_TRUE(root.child("b").as_bool());
    EXPECT_EQ(root.child("c").as_choice({"linear", "log"}), "log");
    EXPECT_NE(error_of([&] { root.child("bad").as_number(); }).find("expected a finite number"), std::string::npos);
    EXPECT_NE(error_of([&] { root.child("n").as_unsigned(); }).find("whole number"), std::string::npos);
}

TEST(StrictNode, AMissingFileIsNamedWithItsResolvedPath) {
    const std::string message = error_of([] { load_yaml_file("no/such/scenario.yaml", "scenario", raise_reader_error); });
    const std::string resolved = (std::filesystem::current_path() / "no/such/scenario.yaml").lexically_normal().string();
    EXPECT_NE(message.find("no/such/scenario.yaml: cannot read the scenario file: no such file"), std::string::npos) << message;
    EXPECT_NE(message.find(resolved), std::string::npos) << message;
}

TEST(StrictNode, BadYamlIsPlacedByLine) {
    const auto file = std::filesystem::temp_directory_path() / ("strict-node-" + std::to_string(::getpid()) + ".yaml");
    std::ofstream(file) << "a: 1\nb: [1, 2\n";
    const std::string message = error_of([&] { load_yaml_file(file, "matrix", raise_reader_error); });
    std::filesystem::remove(file);
    EXPECT_EQ(message.rfind(file.string() + ":", 0), 0u) << message;
    EXPECT_NE(message.find("not valid YAML"), std::string::npos) << message;
}

TEST(StrictNode, WithoutAReaderErrorsAreYamlErrors) {
    const StrictNode root = StrictNode::root("g.yaml", YAML::Load("x: 1"), nullptr);
    EXPECT_EQ(root.child("x").as_text(), "1");
    EXPECT_THROW(root.child("x").as_numbers(1), YamlError);
}

}  // namespace
}  // namespace estbench
