// Reads a URDF file with urdfdom into a plain tree of links and joints, with each element's line
// number for error messages. Internal to core/robot.
#pragma once

#include "robot/robot_description.hpp"

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace estbench::robot_detail {

enum class UrdfJointType { fixed, revolute, continuous, other };

struct UrdfJoint {
    std::string name;
    std::string type_name;  // as written in the file
    UrdfJointType type = UrdfJointType::other;
    std::string parent_link, child_link;
    std::array<double, 3> origin_xyz_m{};
    std::array<double, 3> origin_rpy_rad{};
    std::array<double, 3> axis{0.0, 0.0, 1.0};  // unit vector
    std::optional<double> lower_rad, upper_rad;
    double velocity_limit_rad_s = 0.0;
    double effort_limit_nm = 0.0;
    bool has_mimic = false;
    int line = 0;
};

struct UrdfTree {
    std::filesystem::path path;
    std::string robot_name;
    std::string root_link;
    std::vector<LinkDescription> links;
    std::vector<int> link_lines;  // parallel to links
    std::vector<UrdfJoint> joints;

    const UrdfJoint* parent_joint_of(const std::string& link) const;
    int line_of_link(const std::string& link) const;
};

// Throws RobotDescriptionError naming the file, line and element.
UrdfTree read_urdf_tree(const std::filesystem::path& path);

}  // namespace estbench::robot_detail
