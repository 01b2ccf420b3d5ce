// forward_kinematics: the Jaco2 model against kinova-ros's home pose and against Kinova's own DH
// table (jaco2-facts.md 1.2), and a two-link arm against its closed-form answer.
#include "sim/simulation.hpp"
#include "sim_fixtures.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>

namespace estbench {
namespace {

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(ForwardKinematics, JacoHomeIsKinovaRosHomePose) {
    const RobotDescription robot = testing::load_jaco();
    const Pose home = forward_kinematics(robot, robot.home_q_rad);
    std::printf("[ figure ] FK at Home: (%.5f, %.5f, %.5f) m, %.2f mm from kinova-ros's home pose\n", home.position_m[0],
                home.position_m[1], home.position_m[2], 1e3 * distance(home.position_m, {0.2123, -0.2572, 0.5096}));
    // kinova-ros pose_action_client.py default home pose (jaco2-facts.md 1.5).
    EXPECT_LT(distance(home.position_m, {0.2123, -0.2572, 0.5096}), 3e-3);
    // The URDF chain evaluated independently in jaco2-facts.md 1.5 (rounded to 0.1 mm).
    EXPECT_LT(distance(home.position_m, {0.2127, -0.2566, 0.5070}), 1e-4);
    // All joints at 180 degrees (the "candle"): (0.000, 0.2595, 0.8769) m, jaco2-facts.md 4.
    const Pose candle = forward_kinematics(robot, std::vector<double>(6, M_PI));
    EXPECT_LT(distance(candle.position_m, {0.0, 0.2595, 0.8769}), 1e-4);
}

// Kinova's classic DH chain for j2n6 (driver kinova_arm_kinematics.cpp), theta = s q + o.
Eigen::Isometry3d dh_end_effector(const std::vector<double>& q) {
    const double aa = M_PI / 6, ratio = std::sin(aa) / std::sin(2 * aa);
    const double D1 = 0.2755, D2 = 0.41, D3 = 0.2073, D4 = 0.0741, D5 = 0.0741, D6 = 0.16, e2 = 0.0098;
    const double alpha[6] = {M_PI / 2, M_PI, M_PI / 2, 2 * aa, 2 * aa, M_PI};
    const double a[6] = {0, D2, 0, 0, 0, 0};
    const double d[6] = {D1, 0, -e2, -(D3 + ratio * D4), -ratio * (D4 + D5), -(ratio * D5 + D6)};
    const double sign[6] = {-1, 1, 1, 1, 1, 1};
    const double offset[6] = {0, -M_PI / 2, M_PI / 2, 0, -M_PI, M_PI / 2};
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 6; ++i) {
        const double theta = sign[i] * q[std::size_t(i)] + offset[i];
        T = T * Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(a[i], 0, d[i]) *
            Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
    }
    return T;
}

TEST(ForwardKinematics, JacoAgreesWithKinovaDhTable) {
    const RobotDescription robot = testing::load_jaco();
    std::mt19937 random(7);
    std::uniform_real_distribution<double> angle(0.9, 5.4);
    double worst_position_m = 0.0, worst_rotation = 0.0;
    for (int trial = 0; trial < 50; ++trial) {
        std::vector<double> q(6);
        for (double& value : q) value = angle(random);
        const Pose pose = forward_kinematics(robot, q);
        const Eigen::Isometry3d dh = dh_end_effector(q);
        worst_position_m = std::max(
            worst_position_m, distance(pose.position_m, {dh.translation()[0], dh.translation()[1], dh.translation()[2]}));
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                worst_rotation = std::max(worst_rotation, std::abs(pose.rotation[std::size_t(3 * i + j)] - dh.linear()(i, j)));
    }
    std::printf("[ figure ] URDF chain vs Kinova DH table over 50 configurations: %.3g m, rotation entries %.3g\n",
                worst_position_m, worst_rotation);
    // jaco2-facts.md 1.5 found 7.5e-5 from the URDF's rounded wrist offsets (0.03703, 0.06414).
    EXPECT_LT(worst_position_m, 1e-4);
    EXPECT_LT(worst_rotation, 1e-4);
}

const char* planar_urdf = R"(<?xml version="1.0"?>
<robot name="planar">
  <link name="base"/>
  <joint name="j1" type="continuous">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.3" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
  </joint>
  <link name="l1"><inertial><mass value="1"/><origin xyz="0.25 0 0"/><inertia ixx="1e-3" iyy="1e-2" izz="1e-2" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j2" type="continuous">
    <parent link="l1"/><child link="l2"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 -1"/>
  </joint>
  <link name="l2"><inertial><mass value="1"/><origin xyz="0.2 0 0"/><inertia ixx="1e-3" iyy="1e-2" izz="1e-2" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="tool" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0.4 0 0" rpy="0 0 0.5"/></joint>
  <link name="tip"/>
</robot>
)";
const char* planar_side = R"(end_effector_link: tip
home_q_rad: [0, 0]
joints:
  j1: {peak_torque_nm: 50, viscous_friction_nm_s_per_rad: 0, coulomb_friction_nm: 0, encoder_counts_per_turn: 4096}
  j2: {peak_torque_nm: 50, viscous_friction_nm_s_per_rad: 0, coulomb_friction_nm: 0, encoder_counts_per_turn: 4096}
)";

TEST(ForwardKinematics, PlanarArmMatchesClosedForm) {
    testing::ScratchDir dir;
    const RobotDescription robot =
        load_robot_description(dir.write("planar.urdf", planar_urdf), dir.write("planar.yaml", planar_side));
    // Joint 1 turns about -y of the base (rpy rolls its z onto -y), joint 2 about the opposite
    // axis: in the base x-z plane the arm is a planar 2R arm with angles q1 and q1 - q2.
    for (const auto& [q1, q2] : {std::pair{0.0, 0.0}, {0.4, -1.1}, {2.0, 0.7}}) {
        const Pose pose = forward_kinematics(robot, {q1, q2});
        const double x = 0.5 * std::cos(q1) + 0.4 * std::cos(q1 - q2);
        const double z = 0.3 + 0.5 * std::sin(q1) + 0.4 * std::sin(q1 - q2);
        EXPECT_NEAR(pose.position_m[0], x, 1e-12);
        EXPECT_NEAR(pose.position_m[1], 0.0, 1e-12);
        EXPECT_NEAR(pose.position_m[2], z, 1e-12);
        // The tool frame's x axis points along the arm turned by the fixed 0.5 rad about the
        // tool's z (= base -y after the roll): angle q1 - q2 + 0.5 in the x-z plane.
        EXPECT_NEAR(pose.rotation[0], std::cos(q1 - q2 + 0.5), 1e-12);
        EXPECT_NEAR(pose.rotation[6], std::sin(q1 - q2 + 0.5), 1e-12);
    }
}

TEST(ForwardKinematics, WrongJointCountIsAnError) {
    const RobotDescription robot = testing::load_jaco();
    EXPECT_THROW(forward_kinematics(robot, {0.0, 1.0}), SimulationError);
}

}  // namespace
}  // namespace estbench
