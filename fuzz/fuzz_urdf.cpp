// Fuzzes the robot description reader: a URDF and its actuator side file (YAML), read by
// load_robot_description. The input is split at its first NUL byte: URDF before, side file
// after (no NUL: the whole input is the URDF and the side file is empty).
#include "fuzz_input.hpp"
#include "robot/robot_description.hpp"

#include <exception>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view all = estbench::fuzz::as_text(data, size);
    const auto nul = all.find('\0');
    const std::string_view urdf = all.substr(0, nul);
    const std::string_view side = nul == std::string_view::npos ? std::string_view() : all.substr(nul + 1);
    const auto urdf_file = estbench::fuzz::write_input("robot.urdf", urdf);
    const auto side_file = estbench::fuzz::write_input("robot_actuators.yaml", side);
    try {
        estbench::load_robot_description(urdf_file, side_file);
    } catch (const std::exception&) {
    }
    return 0;
}
