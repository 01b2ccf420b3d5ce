// gravity_torques: a pendulum against m g l cos(q), with and without a payload in the hand, and
// the Jaco2's "candle" pose, where kinova-ros zeroes its torque sensors.
#include "sim/simulation.hpp"
#include "sim_fixtures.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

constexpr double g_m_s2 = 9.80665;

const char* pendulum_urdf = R"(<?xml version="1.0"?>
<robot name="pendulum">
  <link name="base"/>
  <joint name="hinge" type="continuous">
    <parent link="base"/><child link="arm"/><origin xyz="0 0 1"/><axis xyz="0 1 0"/>
  </joint>
  <link name="arm"><inertial><mass value="2"/><origin xyz="0.3 0 0"/><inertia ixx="1e-3" iyy="2e-2" izz="2e-2" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="wrist" type="fixed"><parent link="arm"/><child link="hand"/><origin xyz="0.5 0 0" rpy="0 1.5707963267948966 0"/></joint>
  <link name="hand"/>
</robot>
)";
const char* pendulum_side = R"(end_effector_link: hand
home_q_rad: [0]
joints:
  hinge: {peak_torque_nm: 50, viscous_friction_nm_s_per_rad: 0, coulomb_friction_nm: 0, encoder_counts_per_turn: 4096}
)";

TEST(GravityTorques, PendulumMatchesClosedForm) {
    testing::ScratchDir dir;
    const RobotDescription robot =
        load_robot_description(dir.write("p.urdf", pendulum_urdf), dir.write("p.yaml", pendulum_side));
    PayloadSpec payload;
    payload.mass_kg = 0.4;
    // The hand frame is turned 90 degrees about y, so its z axis is the arm's x axis: an offset
    // of 0.05 m along hand z moves the payload 0.05 m further out along the arm.
    payload.offset_in_hand_m = {0.0, 0.0, 0.05};
    for (double q : {0.0, 0.7, 2.0, -1.2}) {
        // Positive q turns the arm's x axis down toward -z; gravity then pulls it further.
        const double hold_nm = -2.0 * g_m_s2 * 0.3 * std::cos(q);
        EXPECT_NEAR(gravity_torques(robot, {q}, std::nullopt)[0], hold_nm, 1e-12);
        EXPECT_NEAR(gravity_torques(robot, {q}, payload)[0], hold_nm - 0.4 * g_m_s2 * 0.55 * std::cos(q), 1e-12);
    }
}

TEST(GravityTorques, JacoCandlePoseNeedsAlmostNoTorque) {
    const RobotDescription robot = testing::load_jaco();
    const std::vector<double> candle(6, M_PI);
    for (double tau : gravity_torques(robot, candle, std::nullopt)) EXPECT_LT(std::abs(tau), 1e-3);
    // At Home the shoulder and elbow carry the arm.
    const std::vector<double> home = gravity_torques(robot, robot.home_q_rad, std::nullopt);
    EXPECT_GT(std::abs(home[1]), 1.0);
    EXPECT_GT(std::abs(home[2]), 1.0);
    EXPECT_NEAR(home[0], 0.0, 1e-12);  // joint 1's axis is vertical
}

}  // namespace
}  // namespace estbench
