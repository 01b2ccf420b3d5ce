// Scenario files written by tests into the build tree, and the shipped robot's paths.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace estbench::test {

inline std::filesystem::path test_output_dir(const std::string& test_name) {
    const std::filesystem::path dir =
        std::filesystem::path(ESTBENCH_BINARY_DIR) / "test_output" / "scenario" / test_name;
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::filesystem::path shipped_scenario(const std::string& name) {
    return std::filesystem::path(ESTBENCH_SOURCE_DIR) / "scenarios" / (name + ".yaml");
}

// The robot: section with absolute paths to the shipped Jaco2 files (lines 2-4 of a file that
// starts with "name: ...").
inline std::string jaco2_robot_section() {
    const std::filesystem::path robots = std::filesystem::path(ESTBENCH_SOURCE_DIR) / "robots" / "jaco2";
    return "robot:\n  urdf: " + (robots / "j2n6s300.urdf").string() +
           "\n  side_file: " + (robots / "j2n6s300_actuators.yaml").string() + "\n";
}

inline std::filesystem::path write_file(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
    return file;
}

}  // namespace estbench::test
