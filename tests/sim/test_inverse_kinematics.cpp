// inverse_kinematics (Simbody Assembler): poses reached from nearby seeds come back to within the
// tolerance, inside the joint limits; unreachable targets give no solution.
#include "sim/simulation.hpp"
#include "sim_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

double position_error_m(const Pose& a, const Pose& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < 3; ++i) sum += (a.position_m[i] - b.position_m[i]) * (a.position_m[i] - b.position_m[i]);
    return std::sqrt(sum);
}

// Angle of the rotation between two poses (rad).
double rotation_error_rad(const Pose& a, const Pose& b) {
    double trace = 0.0;  // trace(Ra^T Rb)
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t k = 0; k < 3; ++k) trace += a.rotation[3 * k + i] * b.rotation[3 * k + i];
    return std::acos(std::clamp((trace - 1.0) / 2.0, -1.0, 1.0));
}

void expect_within_limits(const RobotDescription& robot, const std::vector<double>& q) {
    for (std::size_t j = 0; j < q.size(); ++j) {
        if (robot.joints[j].lower_rad) EXPECT_GE(q[j], *robot.joints[j].lower_rad);
        if (robot.joints[j].upper_rad) EXPECT_LE(q[j], *robot.joints[j].upper_rad);
    }
}

TEST(InverseKinematics, RoundTripFromPerturbedSeeds) {
    const RobotDescription robot = testing::load_jaco();
    const std::vector<std::vector<double>> configurations{
        robot.home_q_rad,
        {4.3, 2.4, 1.5, 4.0, 1.9, 0.4},
        {5.2, 3.4, 0.9, 3.1, 1.2, 2.0},
    };
    for (const auto& q_true : configurations) {
        const Pose target = forward_kinematics(robot, q_true);
        std::vector<double> seed = q_true;
        for (std::size_t j = 0; j < seed.size(); ++j) seed[j] += (j % 2 ? -0.15 : 0.12);
        const auto q = inverse_kinematics(robot, target, seed);
        ASSERT_TRUE(q.has_value());
        const Pose reached = forward_kinematics(robot, *q);
        EXPECT_LT(position_error_m(reached, target), 1e-5);
        EXPECT_LT(rotation_error_rad(reached, target), 1e-3);
        expect_within_limits(robot, *q);
        // Continuous joints come back on the seed's turn.
        for (std::size_t j = 0; j < q->size(); ++j) EXPECT_LT(std::abs((*q)[j] - seed[j]), M_PI + 1e-9);
    }
}

TEST(InverseKinematics, PositionOnly) {
    const RobotDescription robot = testing::load_jaco();
    Pose target = forward_kinematics(robot, robot.home_q_rad);
    target.position_m[2] -= 0.10;  // 10 cm lower, any orientation
    const auto q = inverse_kinematics(robot, target, robot.home_q_rad, false, 1e-6);
    ASSERT_TRUE(q.has_value());
    EXPECT_LT(position_error_m(forward_kinematics(robot, *q), target), 1e-6);
    expect_within_limits(robot, *q);
}

TEST(InverseKinematics, UnreachableTargetHasNoSolution) {
    const RobotDescription robot = testing::load_jaco();
    Pose target = forward_kinematics(robot, robot.home_q_rad);
    target.position_m = {1.5, 0.0, 0.3};  // reach is about 0.9 m
    EXPECT_FALSE(inverse_kinematics(robot, target, robot.home_q_rad).has_value());
    EXPECT_FALSE(inverse_kinematics(robot, target, robot.home_q_rad, false).has_value());
}

}  // namespace
}  // namespace estbench
