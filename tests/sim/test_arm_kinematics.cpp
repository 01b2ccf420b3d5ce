// ArmKinematics: one set of Simbody models reused across many calls gives, bit for bit, the
// answers of the free functions, which build fresh models per call; the order of the calls
// (forward, IK with and without orientation, paths, unreachable targets) leaves no trace.
#include "sim/simulation.hpp"
#include "sim_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace estbench {
namespace {

void expect_same_pose(const Pose& a, const Pose& b) {
    EXPECT_EQ(a.position_m, b.position_m);
    EXPECT_EQ(a.rotation, b.rotation);
}

const std::vector<std::vector<double>>& configurations() {
    static const std::vector<std::vector<double>> q{
        {4.3, 2.4, 1.5, 4.0, 1.9, 0.4},
        {5.2, 3.4, 0.9, 3.1, 1.2, 2.0},
        {4.8, 2.9, 1.0, 4.2, 1.4, 1.3},
    };
    return q;
}

TEST(ArmKinematics, ForwardMatchesFreshModels) {
    const RobotDescription robot = testing::load_jaco();
    ArmKinematics kinematics(robot);
    for (int pass = 0; pass < 2; ++pass)
        for (const std::vector<double>& q : configurations()) expect_same_pose(kinematics.forward(q), forward_kinematics(robot, q));
}

TEST(ArmKinematics, InverseMatchesFreshModelsWhateverCameBefore) {
    const RobotDescription robot = testing::load_jaco();
    ArmKinematics kinematics(robot);
    Pose unreachable = forward_kinematics(robot, robot.home_q_rad);
    unreachable.position_m = {3.0, 0.0, 0.5};  // 3 m away: beyond the arm's reach
    for (const std::vector<double>& q_true : configurations()) {
        const Pose target = forward_kinematics(robot, q_true);
        std::vector<double> seed = q_true;
        for (std::size_t j = 0; j < seed.size(); ++j) seed[j] += (j % 2 ? -0.15 : 0.12);
        const auto reused = kinematics.inverse(target, seed);
        ASSERT_TRUE(reused.has_value());
        EXPECT_EQ(*reused, *inverse_kinematics(robot, target, seed));
        const auto position_only = kinematics.inverse(target, robot.home_q_rad, false, 1e-6);
        EXPECT_EQ(position_only, inverse_kinematics(robot, target, robot.home_q_rad, false, 1e-6));
        EXPECT_FALSE(kinematics.inverse(unreachable, seed).has_value());
        // A forward call in between changes nothing either.
        expect_same_pose(kinematics.forward(*reused), forward_kinematics(robot, *reused));
    }
}

TEST(ArmKinematics, PathMatchesFreshModelsAfterOtherCalls) {
    const RobotDescription robot = testing::load_jaco();
    std::vector<Pose> poses;
    for (int k = 0; k <= 8; ++k) {
        std::vector<double> q = robot.home_q_rad;
        q[0] += 0.02 * k;
        q[2] -= 0.015 * k;
        poses.push_back(forward_kinematics(robot, q));
    }
    ArmKinematics kinematics(robot);
    ASSERT_TRUE(kinematics.inverse(poses.back(), robot.home_q_rad).has_value());
    const IkPathResult reused = kinematics.inverse_path(poses, robot.home_q_rad);
    const IkPathResult fresh = inverse_kinematics_path(robot, poses, robot.home_q_rad);
    EXPECT_FALSE(reused.failed_knot.has_value());
    EXPECT_EQ(reused.q_rad, fresh.q_rad);
}

// Every configuration's end effector lies inside the reach ball (its radius is a sum of fixed
// lengths, so it holds whatever the joint angles), and a target just outside has no solution.
TEST(ArmKinematics, TheReachBallHoldsEveryConfiguration) {
    const RobotDescription robot = testing::load_jaco();
    ArmKinematics kinematics(robot);
    const ArmKinematics::ReachBall ball = kinematics.reach();
    EXPECT_GT(ball.radius_m, 0.5);  // the Jaco2 reaches 0.9 m from its shoulder
    EXPECT_LT(ball.radius_m, 1.5);
    std::mt19937_64 random(12);
    std::uniform_real_distribution<double> angle_rad(0.0, 2.0 * M_PI);
    double farthest_m = 0.0;
    for (int k = 0; k < 2000; ++k) {
        std::vector<double> q(robot.joint_count());
        for (double& a : q) a = angle_rad(random);  // limits ignored: the bound holds anyway
        const Pose pose = kinematics.forward(q);
        const double distance_m = std::hypot(pose.position_m[0] - ball.centre_m[0], pose.position_m[1] - ball.centre_m[1],
                                             pose.position_m[2] - ball.centre_m[2]);
        EXPECT_LE(distance_m, ball.radius_m + 1e-12);
        farthest_m = std::max(farthest_m, distance_m);
    }
    EXPECT_GT(farthest_m, 0.8 * ball.radius_m);  // a bound, but not a loose one
    Pose outside = kinematics.forward(robot.home_q_rad);
    outside.position_m = {ball.centre_m[0], ball.centre_m[1], ball.centre_m[2] + ball.radius_m + 1e-3};
    EXPECT_FALSE(kinematics.inverse(outside, robot.home_q_rad).has_value());
    EXPECT_FALSE(kinematics.inverse(outside, robot.home_q_rad, false).has_value());
    const IkPathResult path = kinematics.inverse_path({kinematics.forward(robot.home_q_rad), outside}, robot.home_q_rad);
    EXPECT_EQ(path.failed_knot, std::optional<std::size_t>(1));
}

TEST(ArmKinematics, AWrongJointCountIsAnError) {
    const RobotDescription robot = testing::load_jaco();
    ArmKinematics kinematics(robot);
    EXPECT_THROW(kinematics.forward({0.0, 1.0}), SimulationError);
    EXPECT_THROW(kinematics.inverse(Pose{}, {0.0}), SimulationError);
}

}  // namespace
}  // namespace estbench
