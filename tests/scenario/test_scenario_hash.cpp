// The content hash covers the scenario file and both robot files, byte for byte.
#include "scenario/scenario.hpp"
#include "scenario/scenario_hash.hpp"
#include "scenario_files.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace estbench {
namespace {

namespace fs = std::filesystem;

// A copy of the periodic toy and the robot files, with robot paths relative to the copy.
fs::path copy_scenario(const std::string& folder) {
    const fs::path dir = test::test_output_dir("hash") / folder;
    fs::create_directories(dir / "robots" / "jaco2");
    fs::create_directories(dir / "scenarios");
    const fs::path robots = fs::path(ESTBENCH_SOURCE_DIR) / "robots" / "jaco2";
    for (const char* f : {"j2n6s300.urdf", "j2n6s300_actuators.yaml"})
        fs::copy_file(robots / f, dir / "robots" / "jaco2" / f, fs::copy_options::overwrite_existing);
    fs::copy_file(test::shipped_scenario("periodic_toy"), dir / "scenarios" / "periodic_toy.yaml",
                  fs::copy_options::overwrite_existing);
    return dir;
}

void append(const fs::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::app | std::ios::binary);
    out << text;
}

TEST(ScenarioHash, SameBytesSameHashWherever) {
    const fs::path a = copy_scenario("a"), b = copy_scenario("b");
    const Scenario sa = load_scenario(a / "scenarios" / "periodic_toy.yaml");
    const Scenario sb = load_scenario(b / "scenarios" / "periodic_toy.yaml");
    EXPECT_EQ(sa.content_hash, sb.content_hash);
    EXPECT_EQ(sa.content_hash, load_scenario(test::shipped_scenario("periodic_toy")).content_hash);
}

TEST(ScenarioHash, AnyFileChangesIt) {
    const std::string original =
        scenario_content_hash(test::shipped_scenario("periodic_toy"),
                              fs::path(ESTBENCH_SOURCE_DIR) / "robots/jaco2/j2n6s300.urdf",
                              fs::path(ESTBENCH_SOURCE_DIR) / "robots/jaco2/j2n6s300_actuators.yaml");
    const struct {
        const char* folder;
        const char* file;
    } edits[] = {{"edit_scenario", "scenarios/periodic_toy.yaml"},
                 {"edit_urdf", "robots/jaco2/j2n6s300.urdf"},
                 {"edit_side", "robots/jaco2/j2n6s300_actuators.yaml"}};
    for (const auto& edit : edits) {
        const fs::path dir = copy_scenario(edit.folder);
        append(dir / edit.file, "\n");  // a harmless byte: the files still load
        const Scenario s = load_scenario(dir / "scenarios" / "periodic_toy.yaml");
        EXPECT_NE(s.content_hash, original) << edit.file;
        EXPECT_EQ(s.content_hash.size(), 64u);
    }
}

TEST(ScenarioHash, OrderOfFilesMatters) {
    const fs::path scenario = test::shipped_scenario("chirp");
    const fs::path urdf = fs::path(ESTBENCH_SOURCE_DIR) / "robots/jaco2/j2n6s300.urdf";
    const fs::path side = fs::path(ESTBENCH_SOURCE_DIR) / "robots/jaco2/j2n6s300_actuators.yaml";
    EXPECT_NE(scenario_content_hash(scenario, urdf, side), scenario_content_hash(scenario, side, urdf));
    EXPECT_EQ(scenario_content_hash(scenario, urdf, side), scenario_content_hash(scenario, urdf, side));
}

}  // namespace
}  // namespace estbench
