// load_robot_description: the shipped Jaco2 files give the numbers written in them, another
// robot's URDF works the same way, and bad files get errors naming file, line and element/key.
#include "robot/robot_description.hpp"
#include "sim_fixtures.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

using testing::ScratchDir;

constexpr double deg = M_PI / 180.0;

TEST(RobotDescription, JacoChainLimitsAndActuators) {
    const RobotDescription robot = testing::load_jaco();
    EXPECT_EQ(robot.name, "j2n6s300");
    EXPECT_EQ(robot.base_link, "root");
    EXPECT_EQ(robot.end_effector_link, "j2n6s300_end_effector");
    ASSERT_EQ(robot.joint_count(), 6u);
    for (std::size_t j = 0; j < 6; ++j) {
        const JointDescription& joint = robot.joints[j];
        EXPECT_EQ(joint.name, "j2n6s300_joint_" + std::to_string(j + 1));
        const bool big = j < 3;
        EXPECT_NEAR(joint.velocity_limit_rad_s, (big ? 36.0 : 48.0) * deg, 1e-12);
        EXPECT_EQ(joint.peak_torque_nm, big ? 30.5 : 6.8);
        EXPECT_EQ(joint.encoder_counts_per_turn, big ? 3686400.0 : 2534400.0);
        EXPECT_GT(joint.coulomb_friction_nm, 0.0);
        EXPECT_GT(joint.viscous_friction_nm_s_per_rad, 0.0);
    }
    EXPECT_EQ(robot.joints[1].effort_limit_nm, 80.0);
    ASSERT_TRUE(robot.joints[1].lower_rad && robot.joints[1].upper_rad);
    EXPECT_NEAR(*robot.joints[1].lower_rad, 47.0 * deg, 1e-12);
    EXPECT_NEAR(*robot.joints[1].upper_rad, 313.0 * deg, 1e-12);
    EXPECT_NEAR(*robot.joints[2].lower_rad, 19.0 * deg, 1e-12);
    EXPECT_FALSE(robot.joints[0].lower_rad);  // continuous
    EXPECT_FALSE(robot.joints[5].upper_rad);
    EXPECT_EQ(robot.joints[3].parent_link, "j2n6s300_link_3");
    EXPECT_NEAR(robot.joints[3].origin_xyz_m[1], 0.2073, 1e-15);

    const std::vector<double> home{4.8046852, 2.92482, 1.002, 4.2031852, 1.4458, 1.3233};
    EXPECT_EQ(robot.home_q_rad, home);
    // base + end effector + 3 fingers x 2 links; nothing movable off the chain.
    EXPECT_EQ(robot.fixed_joints.size(), 8u);
    EXPECT_TRUE(robot.locked_joints.empty());

    double moving_mass_kg = 0.0;
    for (const LinkDescription& link : robot.links)
        if (link.name != "j2n6s300_link_base") moving_mass_kg += link.mass_kg;
    EXPECT_NEAR(moving_mass_kg, 4.317, 5e-4);  // jaco2-facts 2.1: links 1-6 plus six finger links
}

// A two-link arm written for this test: one revolute joint about -y, a finger on a revolute joint
// off the chain (held at zero), an inertia given in a rotated inertial frame.
const char* two_link_urdf = R"(<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <axis xyz="0 -2 0"/>
    <limit lower="-1" upper="2" effort="10" velocity="1.5"/>
  </joint>
  <link name="upper">
    <inertial>
      <mass value="2.0"/>
      <origin xyz="0.2 0 0" rpy="0 0 1.5707963267948966"/>
      <inertia ixx="0.02" iyy="0.03" izz="0.04" ixy="0" ixz="0" iyz="0"/>
    </inertial>
  </link>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="lower"/>
    <origin xyz="0.4 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit effort="5" velocity="2"/>
  </joint>
  <link name="lower">
    <inertial><mass value="1.0"/><origin xyz="0.15 0 0"/><inertia ixx="0.001" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
  <joint name="tool" type="fixed">
    <parent link="lower"/><child link="tip"/><origin xyz="0.3 0 0" rpy="0 0 0"/>
  </joint>
  <link name="tip"/>
  <joint name="finger" type="revolute">
    <parent link="lower"/><child link="finger_link"/><origin xyz="0.3 0.02 0"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="finger_link">
    <inertial><mass value="0.05"/><origin xyz="0.01 0 0"/><inertia ixx="1e-6" iyy="1e-6" izz="1e-6" ixy="0" ixz="0" iyz="0"/></inertial>
  </link>
</robot>
)";

const char* two_link_side = R"(robot: two_link
end_effector_link: tip
home_q_rad: [0.5, -0.25]
joints:
  shoulder: {peak_torque_nm: 12, viscous_friction_nm_s_per_rad: 0.1, coulomb_friction_nm: 0.2, encoder_counts_per_turn: 4096}
  elbow:
    peak_torque_nm: 6
    viscous_friction_nm_s_per_rad: 0.05
    coulomb_friction_nm: 0.1
    coulomb_smoothing_rad_s: 0.02
    encoder_counts_per_turn: 4096
)";

TEST(RobotDescription, AnotherRobotWorksTheSameWay) {
    ScratchDir dir;
    const RobotDescription robot =
        load_robot_description(dir.write("two_link.urdf", two_link_urdf), dir.write("two_link.yaml", two_link_side));
    ASSERT_EQ(robot.joint_count(), 2u);
    EXPECT_EQ(robot.joints[0].name, "shoulder");
    EXPECT_EQ(robot.joints[1].name, "elbow");
    EXPECT_NEAR(robot.joints[0].axis[1], -1.0, 1e-15);  // normalised
    EXPECT_EQ(*robot.joints[0].lower_rad, -1.0);
    EXPECT_EQ(robot.joints[1].coulomb_smoothing_rad_s, 0.02);
    EXPECT_EQ(robot.joints[0].coulomb_smoothing_rad_s, 0.01);  // the default
    EXPECT_EQ(robot.locked_joints, std::vector<std::string>{"finger"});
    EXPECT_EQ(robot.fixed_joints.size(), 2u);  // tool, finger

    // The inertia was given in a frame turned 90 degrees about z: in the link frame x and y swap.
    const auto upper = std::find_if(robot.links.begin(), robot.links.end(),
                                    [](const LinkDescription& l) { return l.name == "upper"; });
    ASSERT_NE(upper, robot.links.end());
    EXPECT_NEAR(upper->inertia_kg_m2[0], 0.03, 1e-15);
    EXPECT_NEAR(upper->inertia_kg_m2[1], 0.02, 1e-15);
    EXPECT_NEAR(upper->inertia_kg_m2[2], 0.04, 1e-15);
    EXPECT_NEAR(upper->inertia_kg_m2[3], 0.0, 1e-15);
    EXPECT_NEAR(upper->com_m[0], 0.2, 1e-15);
}

// Loads, expecting an error whose message contains every one of `parts`.
void expect_error(const std::string& urdf, const std::string& side, const std::vector<std::string>& parts) {
    ScratchDir dir;
    const auto urdf_path = dir.write("robot.urdf", urdf);
    const auto side_path = dir.write("robot.yaml", side);
    try {
        load_robot_description(urdf_path, side_path);
        ADD_FAILURE() << "no error; expected one containing '" << parts.front() << "'";
    } catch (const RobotDescriptionError& error) {
        const std::string message = error.what();
        for (const std::string& part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
    }
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

TEST(RobotDescription, MalformedUrdfNamesFileAndLine) {
    expect_error(replace(two_link_urdf, "<link name=\"tip\"/>", "<link name=\"tip\">"), two_link_side,
                 {"robot.urdf:", "not well-formed XML"});
    expect_error(replace(two_link_urdf, "<parent link=\"upper\"/><child link=\"lower\"/>", "<parent link=\"upper\"/>"),
                 two_link_side, {"robot.urdf:17:", "not a valid URDF", "elbow"});
    expect_error(replace(two_link_urdf, "type=\"continuous\"", "type=\"prismatic\""), two_link_side,
                 {"robot.urdf:17:", "joint 'elbow'", "prismatic"});
    expect_error(replace(two_link_urdf, "ixx=\"0.02\" iyy=\"0.03\" izz=\"0.04\"", "ixx=\"0.01\" iyy=\"0.01\" izz=\"0.05\""),
                 two_link_side, {"robot.urdf:10:", "link 'upper'", "triangle inequality"});
    expect_error(replace(two_link_urdf, "<mass value=\"2.0\"/>", "<mass value=\"-2.0\"/>"), two_link_side,
                 {"robot.urdf", "upper"});
}

// Found by fuzz_urdf (a Jaco2 URDF with joint 3's parent changed to link 6): each link has one
// parent and the root stays, so urdfdom accepts it, and the walk from the end effector to the
// root went round the loop for ever. Here: shoulder hangs `upper` from `tip`, below it. The loop is
// refused from the XML, before urdfdom, on the line of the joint that closes it (the search
// takes links in name order, so here that is elbow).
TEST(RobotDescription, AJointLoopIsAnErrorNotAHang) {
    expect_error(replace(two_link_urdf, "<parent link=\"base\"/><child link=\"upper\"/>",
                         "<parent link=\"tip\"/><child link=\"upper\"/>"),
                 two_link_side,
                 {"robot.urdf:17:", "go round a loop", "joint 'elbow' makes link 'lower' a child of its own descendant",
                  "(links 'lower' -> 'tip' -> 'upper' -> 'lower')", "a URDF is a tree"});
}

TEST(RobotDescription, AJointLoopUrdfdomWouldRejectIsRefusedBeforeIt) {
    // Loops urdfdom rejects (here no root: every link has a parent) leaked its half-built model
    // (fuzz_urdf, LeakSanitizer); the message must be ours, from before urdfdom was called.
    std::string urdf = replace(two_link_urdf, "<link name=\"base\"/>\n", "");
    urdf = replace(urdf, "<parent link=\"base\"/><child link=\"upper\"/>", "<parent link=\"lower\"/><child link=\"upper\"/>");
    expect_error(urdf, two_link_side, {"robot.urdf:16:", "go round a loop", "(links 'lower' -> 'upper' -> 'lower')"});
    expect_error(replace(two_link_urdf, "<parent link=\"lower\"/><child link=\"tip\"/>", "<parent link=\"tip\"/><child link=\"tip\"/>"),
                 two_link_side, {"robot.urdf:26:", "joint 'tool' makes link 'tip' a child of its own descendant", "'tip' -> 'tip'"});
}

TEST(RobotDescription, MalformedSideFileNamesFileLineAndKey) {
    expect_error(two_link_urdf, replace(two_link_side, "    coulomb_smoothing_rad_s: 0.02\n", "    stiction_nm: 0.02\n"),
                 {"robot.yaml:10:", "unknown key 'joints.elbow.stiction_nm'"});
    expect_error(two_link_urdf, replace(two_link_side, "    peak_torque_nm: 6\n", ""),
                 {"robot.yaml:6:", "missing key 'joints.elbow.peak_torque_nm'"});
    expect_error(two_link_urdf, replace(two_link_side, "peak_torque_nm: 6", "peak_torque_nm: six"),
                 {"robot.yaml:7:", "joints.elbow.peak_torque_nm", "expected a number"});
    expect_error(two_link_urdf, replace(two_link_side, "peak_torque_nm: 6", "peak_torque_nm: -6"),
                 {"robot.yaml:7:", "joints.elbow.peak_torque_nm", "> 0"});
    expect_error(two_link_urdf, replace(two_link_side, "end_effector_link: tip", "end_effector_link: hand"),
                 {"robot.yaml:2:", "end_effector_link", "'hand' is not a link of", "robot.urdf"});
    expect_error(two_link_urdf, replace(two_link_side, "[0.5, -0.25]", "[0.5]"),
                 {"robot.yaml:3:", "home_q_rad", "expected 2"});
    expect_error(two_link_urdf, replace(two_link_side, "[0.5, -0.25]", "[2.5, -0.25]"),
                 {"robot.yaml:3:", "home_q_rad[0]", "outside joint 'shoulder' limits"});
    expect_error(two_link_urdf, replace(two_link_side, "  shoulder:", "  wrist:"),
                 {"robot.yaml", "missing key 'joints.shoulder'"});
    expect_error(two_link_urdf, replace(two_link_side, "robot: two_link", "robot: other"),
                 {"robot.yaml:1:", "key 'robot'", "two_link"});
    expect_error(two_link_urdf, "joints: [", {"robot.yaml:", "not valid YAML"});
    expect_error(two_link_urdf, replace(two_link_side, "robot: two_link\n", "robot: two_link\nrobot: two_link\n"),
                 {"robot.yaml:2:", "duplicate key 'robot'"});
}

TEST(RobotDescription, SideFileJointOffTheChainIsAnError) {
    const std::string side = std::string(two_link_side) +
                             "  finger: {peak_torque_nm: 1, viscous_friction_nm_s_per_rad: 0, coulomb_friction_nm: 0, "
                             "encoder_counts_per_turn: 10}\n";
    expect_error(two_link_urdf, side, {"robot.yaml:12:", "joints.finger", "not an actuated joint", "shoulder, elbow"});
}

TEST(RobotDescription, MissingFilesAreNamed) {
    ScratchDir dir;
    const auto side = dir.write("robot.yaml", two_link_side);
    EXPECT_THROW(
        {
            try {
                load_robot_description(dir / "absent.urdf", side);
            } catch (const RobotDescriptionError& e) {
                EXPECT_NE(std::string(e.what()).find("absent.urdf"), std::string::npos);
                throw;
            }
        },
        RobotDescriptionError);
    EXPECT_THROW(load_robot_description(dir.write("r.urdf", two_link_urdf), dir / "absent.yaml"), RobotDescriptionError);
}

}  // namespace
}  // namespace estbench
