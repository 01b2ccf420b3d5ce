// Strict YAML reading: every error names the file, the line and the key.
#include "scenario/scenario_node.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace estbench {
namespace {

ScenarioNode parse(const std::string& text) {
    return ScenarioNode::root("demo.yaml", YAML::Load(text));
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const ScenarioError& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(ScenarioNode, UnknownKeyNamesFileLineAndKey) {
    const ScenarioNode root = parse("name: x\nsimulation:\n  accuracy: 1e-8\n  acuracy: 2\n");
    const std::string message =
        error_of([&] { root.child("simulation").require_mapping({"accuracy", "friction"}); });
    EXPECT_EQ(message, "demo.yaml:4: simulation.acuracy: unknown key (expected one of: accuracy, friction)");
}

TEST(ScenarioNode, DuplicateKeyIsAnError) {
    const ScenarioNode root = parse("name: x\nname: y\n");
    EXPECT_EQ(error_of([&] { root.require_mapping({"name"}); }), "demo.yaml:2: name: given twice");
}

TEST(ScenarioNode, WrongTypeSaysWhatWasExpected) {
    const ScenarioNode root = parse("payload:\n  mass_kg: heavy\n  size: [1, 2]\n");
    EXPECT_EQ(error_of([&] { root.child("payload").child("mass_kg").as_positive_number(); }),
              "demo.yaml:2: payload.mass_kg: expected a finite number, got 'heavy'");
    EXPECT_EQ(error_of([&] { root.child("payload").child("size").as_numbers(3); }),
              "demo.yaml:3: payload.size: expected a list of 3 values, got 2");
    EXPECT_EQ(error_of([&] { root.child("payload").child("size").as_text(); }),
              "demo.yaml:3: payload.size: expected a text, got a list");
}

TEST(ScenarioNode, MissingKeyNamesItsParentsLine) {
    const ScenarioNode root = parse("name: x\ntrajectory:\n  type: chirp\n");
    EXPECT_EQ(error_of([&] { root.child("trajectory").required("duration_s"); }),
              "demo.yaml:3: trajectory.duration_s: missing: this key is required");
}

TEST(ScenarioNode, RangesAndChoices) {
    const ScenarioNode root = parse("a: -1\nb: 0\nc: maybe\nd: sideways\ne: inf\n");
    EXPECT_EQ(error_of([&] { root.child("a").as_non_negative_number(); }),
              "demo.yaml:1: a: expected a number >= 0, got '-1'");
    EXPECT_EQ(error_of([&] { root.child("b").as_positive_number(); }),
              "demo.yaml:2: b: expected a number > 0, got '0'");
    EXPECT_EQ(error_of([&] { root.child("c").as_bool(); }), "demo.yaml:3: c: expected true or false, got 'maybe'");
    EXPECT_EQ(error_of([&] { root.child("d").as_choice({"linear", "exponential"}); }),
              "demo.yaml:4: d: expected one of linear, exponential, got 'sideways'");
    EXPECT_EQ(error_of([&] { root.child("e").as_number(); }), "demo.yaml:5: e: expected a finite number, got 'inf'");
}

TEST(ScenarioNode, ListElementsCarryTheirIndexAndLine) {
    const ScenarioNode root = parse("joints:\n  - {amplitude_deg: 1}\n  - {amplitude_deg: x}\n");
    const ScenarioNode second = root.child("joints").element(1);
    EXPECT_EQ(second.key(), "joints[1]");
    EXPECT_EQ(second.line(), 3);
    EXPECT_EQ(error_of([&] { second.child("amplitude_deg").as_number(); }),
              "demo.yaml:3: joints[1].amplitude_deg: expected a finite number, got 'x'");
}

TEST(ScenarioNode, ReadsValues) {
    const ScenarioNode root = parse("n: 2.5\nflag: false\nlist: [1, -2, +3e-1]\nid: pick_and-place.v2\n");
    EXPECT_EQ(root.child("n").as_positive_number(), 2.5);
    EXPECT_FALSE(root.child("flag").as_bool());
    EXPECT_EQ(root.child("list").as_numbers(3), (std::vector<double>{1.0, -2.0, 0.3}));
    EXPECT_EQ(root.child("id").as_identifier(), "pick_and-place.v2");
    EXPECT_FALSE(root.child("absent").present());
}

}  // namespace
}  // namespace estbench
