// The computed-torque controller: it tracks a smooth move within a stated bound, its actuator
// torques never exceed the side file's peak torques (also when a move asks for more), and with no
// model error it tracks exactly.
#include "sim/simulation.hpp"
#include "sim_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace estbench {
namespace {

std::vector<double> offset(std::vector<double> q, const std::vector<double>& by) {
    for (std::size_t j = 0; j < q.size(); ++j) q[j] += by[j];
    return q;
}

// Largest |torque| / peak torque over all joints and reports.
double torque_ratio(const RobotDescription& robot, const SimulationResult& result) {
    double ratio = 0.0;
    for (std::size_t k = 0; k < result.applied_torque_nm.sample_count(); ++k)
        for (std::size_t j = 0; j < robot.joint_count(); ++j)
            ratio = std::max(ratio, std::abs(result.applied_torque_nm.at(k, j)) / robot.joints[j].peak_torque_nm);
    return ratio;
}

double speed_ratio(const RobotDescription& robot, const SimulationResult& result) {
    double ratio = 0.0;
    for (std::size_t k = 0; k < result.truth.sample_count(); ++k)
        for (std::size_t j = 0; j < robot.joint_count(); ++j)
            ratio = std::max(ratio, std::abs(result.truth.velocity_rad_s.at(k, j)) / robot.joints[j].velocity_limit_rad_s);
    return ratio;
}

// A 2.5 s rest-to-rest move of every joint; minimum-jerk peak speed is 1.875 x distance /
// duration, here 0.60, 0.45, 0.60 rad/s (limit 0.63) and 0.75 rad/s (limit 0.84).
testing::MinimumJerkMove smooth_move(const RobotDescription& robot) {
    return testing::MinimumJerkMove(robot.home_q_rad, offset(robot.home_q_rad, {0.8, -0.6, 0.8, 1.0, -1.0, 1.0}), 0.2,
                                    2.5, 0.8);
}

TEST(Tracking, SmoothMoveWithFrictionStaysWithinBound) {
    const RobotDescription robot = testing::load_jaco();
    const auto reference = smooth_move(robot);
    SimulationOptions options;
    options.report_rate_hz = 1000.0;
    const SimulationResult result = simulate(robot, reference, options);
    std::printf("[ figure ] smooth move, friction (80%% compensated): max tracking error %.3g rad, peak speed %.2f "
                "of limit, peak torque %.2f of peak, %ld steps\n",
                result.max_tracking_error_rad, speed_ratio(robot, result), torque_ratio(robot, result),
                result.integrator_steps);
    for (std::size_t j = 0; j < robot.joint_count(); ++j) {
        double error = 0.0;
        for (std::size_t k = 0; k < result.truth.sample_count(); ++k)
            error = std::max(error, std::abs(result.truth.position_rad.at(k, j) - result.reference_q_rad.at(k, j)));
        std::printf("[ figure ]   joint %zu: max tracking error %.3g rad\n", j + 1, error);
        // The stated bounds (README): the big joints carry inertia that the uncompensated 20 %
        // of friction cannot push around; the hand's own axis has 1.1e-3 kg·m² and errs most.
        EXPECT_LT(error, j < 3 ? 0.005 : 0.03);
    }
    EXPECT_GT(result.max_tracking_error_rad, 1e-5);  // model error shows
    EXPECT_LE(torque_ratio(robot, result), 1.0);
    EXPECT_LT(speed_ratio(robot, result), 1.0);
    // Recomputing the error from the returned series gives the reported maximum.
    double error = 0.0;
    for (std::size_t i = 0; i < result.truth.position_rad.data.size(); ++i)
        error = std::max(error, std::abs(result.truth.position_rad.data[i] - result.reference_q_rad.data[i]));
    EXPECT_EQ(error, result.max_tracking_error_rad);
}

TEST(Tracking, ExactModelTracksExactly) {
    // No friction and no payload: the controller's model is the plant, so q follows q_ref.
    const RobotDescription robot = testing::load_jaco();
    const auto reference = smooth_move(robot);
    SimulationOptions options;
    options.report_rate_hz = 200.0;
    options.friction = false;
    for (double accuracy : {1e-8, 1e-10}) {
        options.accuracy = accuracy;
        const SimulationResult result = simulate(robot, reference, options);
        std::printf("[ figure ] exact model, accuracy %g: max tracking error %.3g rad\n", accuracy,
                    result.max_tracking_error_rad);
        // The minimum-jerk move is a polynomial: without BDF's 10 ms step cap this case erred
        // by 1e-5 rad at accuracy 1e-10 (see IntegratorKind).
        EXPECT_LT(result.max_tracking_error_rad, 100 * accuracy);
    }
}

TEST(Tracking, TorqueSaturatesAtPeakAndNeverBeyond) {
    // Shoulder and elbow asked to move 2 rad in 0.25 s: a peak of 185 rad/s^2, several times
    // what 30.5 N·m gives them.
    const RobotDescription robot = testing::load_jaco();
    const testing::MinimumJerkMove reference(robot.home_q_rad, offset(robot.home_q_rad, {0, 2.0, -2.0, 0, 0, 0}), 0.1,
                                             0.25, 0.5);
    SimulationOptions options;
    options.report_rate_hz = 1000.0;
    const SimulationResult result = simulate(robot, reference, options);
    EXPECT_DOUBLE_EQ(torque_ratio(robot, result), 1.0);  // reaches the limit ...
    for (std::size_t k = 0; k < result.applied_torque_nm.sample_count(); ++k)
        for (std::size_t j = 0; j < robot.joint_count(); ++j)
            EXPECT_LE(std::abs(result.applied_torque_nm.at(k, j)), robot.joints[j].peak_torque_nm);  // ... never past
    EXPECT_GT(result.max_tracking_error_rad, 0.1);  // so it falls behind
}

}  // namespace
}  // namespace estbench
