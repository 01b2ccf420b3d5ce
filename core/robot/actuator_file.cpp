#include "robot/actuator_file.hpp"

#include "robot/robot_description.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace estbench::robot_detail {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const YAML::Mark& mark,
                       const std::string& what) {
    std::ostringstream message;
    message << path.string();
    if (!mark.is_null()) message << ':' << mark.line + 1;
    message << ": " << what;
    throw RobotDescriptionError(message.str());
}

double read_number(const std::filesystem::path& path, const YAML::Node& node,
                   const std::string& key, bool must_be_positive) {
    double value = 0.0;
    try {
        if (!node.IsScalar()) throw YAML::Exception(node.Mark(), "not a scalar");
        value = node.as<double>();
    } catch (const YAML::Exception&) {
        fail(path, node.Mark(), "key '" + key + "': expected a number");
    }
    if (!std::isfinite(value)) fail(path, node.Mark(), "key '" + key + "': expected a finite number");
    if (must_be_positive ? value <= 0.0 : value < 0.0)
        fail(path, node.Mark(),
             "key '" + key + "': expected a number " + (must_be_positive ? "> 0" : ">= 0") +
                 ", got " + node.Scalar());
    return value;
}

std::string read_string(const std::filesystem::path& path, const YAML::Node& node,
                        const std::string& key) {
    if (!node.IsScalar() || node.Scalar().empty())
        fail(path, node.Mark(), "key '" + key + "': expected a non-empty string");
    return node.Scalar();
}

ActuatorSpec read_joint(const std::filesystem::path& path, const std::string& joint_name,
                        const YAML::Node& key_node, const YAML::Node& node) {
    const std::string prefix = "joints." + joint_name;
    if (!node.IsMap())
        fail(path, key_node.Mark(), "key '" + prefix + "': expected a map of actuator settings");
    ActuatorSpec spec;
    spec.joint_name = joint_name;
    spec.line = key_node.Mark().line + 1;
    std::set<std::string> seen;
    for (const auto& entry : node) {
        const std::string key = entry.first.Scalar();
        const std::string full = prefix + "." + key;
        if (!seen.insert(key).second) fail(path, entry.first.Mark(), "duplicate key '" + full + "'");
        if (key == "peak_torque_nm") {
            spec.peak_torque_nm = read_number(path, entry.second, full, true);
        } else if (key == "viscous_friction_nm_s_per_rad") {
            spec.viscous_friction_nm_s_per_rad = read_number(path, entry.second, full, false);
        } else if (key == "coulomb_friction_nm") {
            spec.coulomb_friction_nm = read_number(path, entry.second, full, false);
        } else if (key == "coulomb_smoothing_rad_s") {
            spec.coulomb_smoothing_rad_s = read_number(path, entry.second, full, true);
        } else if (key == "encoder_counts_per_turn") {
            spec.encoder_counts_per_turn = read_number(path, entry.second, full, true);
        } else {
            fail(path, entry.first.Mark(),
                 "unknown key '" + full +
                     "' (expected peak_torque_nm, viscous_friction_nm_s_per_rad, "
                     "coulomb_friction_nm, coulomb_smoothing_rad_s, encoder_counts_per_turn)");
        }
    }
    for (const char* required : {"peak_torque_nm", "viscous_friction_nm_s_per_rad",
                                 "coulomb_friction_nm", "encoder_counts_per_turn"}) {
        if (!seen.count(required))
            fail(path, key_node.Mark(), "missing key '" + prefix + "." + required + "'");
    }
    return spec;
}

}  // namespace

ActuatorFile read_actuator_file(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw RobotDescriptionError(path.string() + ": cannot open the robot side file");
    YAML::Node root;
    try {
        root = YAML::Load(in);
    } catch (const YAML::Exception& error) {
        fail(path, error.mark, "not valid YAML: " + error.msg);
    }
    if (!root.IsMap()) fail(path, root.Mark(), "expected a map at the top level");

    ActuatorFile file;
    file.path = path;
    bool have_joints = false;
    std::set<std::string> seen;
    for (const auto& entry : root) {
        const std::string key = entry.first.Scalar();
        if (!seen.insert(key).second) fail(path, entry.first.Mark(), "duplicate key '" + key + "'");
        const YAML::Node& value = entry.second;
        if (key == "robot") {
            file.robot_name = read_string(path, value, key);
            file.robot_line = entry.first.Mark().line + 1;
        } else if (key == "end_effector_link") {
            file.end_effector_link = read_string(path, value, key);
            file.end_effector_line = entry.first.Mark().line + 1;
        } else if (key == "home_q_rad") {
            if (!value.IsSequence() || value.size() == 0)
                fail(path, value.Mark(), "key 'home_q_rad': expected a list of joint angles (rad)");
            file.home_line = entry.first.Mark().line + 1;
            for (std::size_t j = 0; j < value.size(); ++j) {
                double q = 0.0;
                try {
                    q = value[j].as<double>();
                } catch (const YAML::Exception&) {
                    fail(path, value[j].Mark(),
                         "key 'home_q_rad[" + std::to_string(j) + "]': expected a number (rad)");
                }
                if (!std::isfinite(q))
                    fail(path, value[j].Mark(),
                         "key 'home_q_rad[" + std::to_string(j) + "]': expected a finite number");
                file.home_q_rad.push_back(q);
            }
        } else if (key == "rated_payload_kg") {
            file.rated_payload_kg = read_number(path, value, key, true);
            file.rated_payload_line = entry.first.Mark().line + 1;
        } else if (key == "joints") {
            if (!value.IsMap() || value.size() == 0)
                fail(path, value.Mark(), "key 'joints': expected a map from joint name to settings");
            have_joints = true;
            std::set<std::string> names;
            for (const auto& joint : value) {
                if (!names.insert(joint.first.Scalar()).second)
                    fail(path, joint.first.Mark(),
                         "duplicate key 'joints." + joint.first.Scalar() + "'");
                file.joints.push_back(read_joint(path, joint.first.Scalar(), joint.first, joint.second));
            }
        } else {
            fail(path, entry.first.Mark(),
                 "unknown key '" + key +
                     "' (expected robot, end_effector_link, home_q_rad, rated_payload_kg, joints)");
        }
    }
    if (file.end_effector_link.empty()) fail(path, root.Mark(), "missing key 'end_effector_link'");
    if (file.home_q_rad.empty()) fail(path, root.Mark(), "missing key 'home_q_rad'");
    if (!have_joints) fail(path, root.Mark(), "missing key 'joints'");
    return file;
}

}  // namespace estbench::robot_detail
