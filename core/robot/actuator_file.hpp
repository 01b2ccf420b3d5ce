// The robot side file: what a URDF cannot hold (actuator peak torques, joint friction, encoder
// resolution, the home configuration, the end-effector link, the rated payload). Internal to core/robot.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace estbench::robot_detail {

struct ActuatorSpec {
    std::string joint_name;
    int line = 0;  // 1-based line of the joint's key in the side file
    double peak_torque_nm = 0.0;
    double viscous_friction_nm_s_per_rad = 0.0;
    double coulomb_friction_nm = 0.0;
    double coulomb_smoothing_rad_s = 0.01;
    double encoder_counts_per_turn = 0.0;
};

struct ActuatorFile {
    std::filesystem::path path;
    std::optional<std::string> robot_name;
    int robot_line = 0;
    std::string end_effector_link;
    int end_effector_line = 0;
    std::vector<double> home_q_rad;
    int home_line = 0;
    std::optional<double> rated_payload_kg;  // the maker's rated payload; absent: not known
    int rated_payload_line = 0;
    std::vector<ActuatorSpec> joints;  // in file order
};

// Parses and checks the side file's own keys and values; throws RobotDescriptionError naming the
// file, line and key.
ActuatorFile read_actuator_file(const std::filesystem::path& path);

}  // namespace estbench::robot_detail
