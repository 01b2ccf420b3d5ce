#include "scenario/joint_targets.hpp"

#include "scenario/scenario_angles.hpp"
#include "sim/simulation.hpp"

#include <cmath>
#include <optional>
#include <sstream>

namespace estbench {

namespace {

std::string joint_label(const RobotDescription& robot, std::size_t j) {
    return "joint " + std::to_string(j + 1) + " (" + robot.joints[j].name + ")";
}

std::string format_list(const std::vector<double>& values, int precision = 4) {
    std::ostringstream text;
    text.precision(precision);
    text << "[";
    for (std::size_t i = 0; i < values.size(); ++i) text << (i ? ", " : "") << values[i];
    text << "]";
    return text.str();
}

std::string format_deg(double rad) {
    std::ostringstream text;
    text.precision(5);
    text << radians_to_degrees(rad) << "°";
    return text.str();
}

std::vector<double> named_configuration(const ScenarioNode& node, const RobotDescription& robot) {
    const std::string name = node.as_text();
    if (name == "home") {
        if (robot.home_q_rad.size() != robot.joint_count())
            node.fail("robot " + robot.name + " has no home configuration in its side file");
        return robot.home_q_rad;
    }
    node.fail("unknown configuration '" + name + "' (robot " + robot.name + " names: home)");
}

// Shifts each continuous joint by whole turns to lie within half a turn of `reference`.
void unwrap_continuous_joints(const RobotDescription& robot, const std::vector<double>& reference,
                              std::vector<double>& q_rad) {
    for (std::size_t j = 0; j < q_rad.size(); ++j) {
        const JointDescription& joint = robot.joints[j];
        if (joint.lower_rad || joint.upper_rad) continue;
        const double turns = std::round((q_rad[j] - reference[j]) / (2.0 * kPi));
        q_rad[j] -= turns * 2.0 * kPi;
    }
}

std::vector<double> cartesian_target(const ScenarioNode& node, ArmKinematics& kinematics,
                                     const std::vector<double>& previous_q_rad) {
    const Pose previous = kinematics.forward(previous_q_rad);
    Pose target = previous;
    const ScenarioNode position = node.child("position_m");
    const ScenarioNode offset = node.child("offset_m");
    const ScenarioNode& used = position.present() ? position : offset;
    const std::vector<double> xyz = used.as_numbers(3);
    for (std::size_t i = 0; i < 3; ++i)
        target.position_m[i] = position.present() ? xyz[i] : previous.position_m[i] + xyz[i];
    std::string orientation_text = "the previous target's orientation";
    if (const auto rpy = read_angles_rad(node, "orientation_rpy", 3)) {
        target.rotation = rotation_from_rpy((*rpy)[0], (*rpy)[1], (*rpy)[2]);
        orientation_text = "orientation rpy " +
                           format_list({radians_to_degrees((*rpy)[0]), radians_to_degrees((*rpy)[1]),
                                        radians_to_degrees((*rpy)[2])}) + "°";
    }
    const double tolerance_m = 1e-5;
    std::optional<std::vector<double>> solution =
        kinematics.inverse(target, previous_q_rad, true, tolerance_m);
    if (!solution) {
        used.fail("the arm cannot reach end-effector position " +
                  format_list({target.position_m[0], target.position_m[1], target.position_m[2]}) +
                  " m with " + orientation_text + ": no inverse-kinematics solution within " +
                  "1e-05 m inside the joint limits, seeded from the previous target");
    }
    unwrap_continuous_joints(kinematics.robot(), previous_q_rad, *solution);
    return *solution;
}

}  // namespace

std::array<double, 9> rotation_from_rpy(double roll_rad, double pitch_rad, double yaw_rad) {
    const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
    const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
    const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
    // Rz(yaw) * Ry(pitch) * Rx(roll)
    return {cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
            sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
            -sp,     cp * sr,                cp * cr};
}

bool has_joint_target(const ScenarioNode& node) {
    for (const char* key : {"q_deg", "q_rad", "named", "position_m", "offset_m"})
        if (node.child(key).present()) return true;
    return false;
}

void check_joint_ranges(const ScenarioNode& node, const RobotDescription& robot,
                        const std::vector<double>& q_rad) {
    for (std::size_t j = 0; j < q_rad.size(); ++j) {
        const JointDescription& joint = robot.joints[j];
        const bool below = joint.lower_rad && q_rad[j] < *joint.lower_rad;
        const bool above = joint.upper_rad && q_rad[j] > *joint.upper_rad;
        if (below || above)
            node.fail(joint_label(robot, j) + " at " + format_deg(q_rad[j]) +
                      " is outside its range " + format_deg(joint.lower_rad.value_or(-INFINITY)) +
                      " .. " + format_deg(joint.upper_rad.value_or(INFINITY)));
    }
}

std::vector<double> read_joint_target(const ScenarioNode& node, ArmKinematics& kinematics,
                                      const std::vector<double>& previous_q_rad) {
    const RobotDescription& robot = kinematics.robot();
    const int kinds = node.count_present({"q_deg", "q_rad", "named", "position_m", "offset_m"});
    if (kinds == 0)
        node.fail("missing a target: give one of q_deg, q_rad, named, position_m, offset_m");
    const bool cartesian = node.child("position_m").present() || node.child("offset_m").present();
    if (!cartesian && (node.child("orientation_rpy_deg").present() ||
                       node.child("orientation_rpy_rad").present()))
        node.fail("orientation_rpy_deg / orientation_rpy_rad only go with position_m or offset_m");

    const std::size_t n = robot.joint_count();
    std::vector<double> q_rad;
    if (cartesian) {
        q_rad = cartesian_target(node, kinematics, previous_q_rad);
        check_joint_ranges(node, robot, q_rad);
    } else if (node.child("named").present()) {
        q_rad = named_configuration(node.child("named"), robot);
        check_joint_ranges(node.child("named"), robot, q_rad);
    } else {
        q_rad = *read_angles_rad(node, "q", n);
        check_joint_ranges(node.child(node.child("q_deg").present() ? "q_deg" : "q_rad"), robot, q_rad);
    }
    return q_rad;
}

}  // namespace estbench
