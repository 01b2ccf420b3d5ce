// The payload: grasped and released as events at exact times. Held still, the arm's actuator
// torques change by what the payload's weight predicts (gravity_torques with and without it),
// and the controller, which does not know the payload, lets the arm sag.
#include "sim/simulation.hpp"
#include "sim_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace estbench {
namespace {

std::vector<double> row(const JointMatrix& m, std::size_t k) { return {m.row_data(k), m.row_data(k) + m.joint_count}; }

std::size_t index_of(const KinematicSeries& truth, double t_s) {
    const auto k = std::size_t(std::lround(t_s * 100.0));
    EXPECT_DOUBLE_EQ(truth.time_s.at(k), t_s);
    return k;
}

TEST(Grasp, HeldStillTorquesChangeByThePayloadWeight) {
    const RobotDescription robot = testing::load_jaco();
    const testing::HoldTrajectory hold(robot.home_q_rad, 4.0);
    SimulationOptions options;
    options.report_rate_hz = 100.0;
    options.friction = false;  // friction near rest would carry part of the load
    options.payload = PayloadSpec{};  // 0.3 kg cylinder at the end-effector frame
    options.payload_events = {{1.0, true}, {2.5, false}};
    const SimulationResult result = simulate(robot, hold, options);
    const KinematicSeries& truth = result.truth;

    const auto before = row(result.applied_torque_nm, index_of(truth, 0.99));
    const auto held = row(result.applied_torque_nm, index_of(truth, 2.49));
    const auto after = row(result.applied_torque_nm, index_of(truth, 4.0));
    const auto q_held = row(truth.position_rad, index_of(truth, 2.49));

    const auto arm = gravity_torques(robot, robot.home_q_rad, std::nullopt);
    const auto arm_and_payload = gravity_torques(robot, robot.home_q_rad, options.payload);
    const auto at_sag = gravity_torques(robot, q_held, options.payload);
    double sag_rad = 0.0;
    for (std::size_t j = 0; j < robot.joint_count(); ++j) {
        const double predicted_jump = arm_and_payload[j] - arm[j];
        std::printf("[ figure ] joint %zu: torque %.4f -> %.4f N·m while held (jump %.4f, payload weight predicts "
                    "%.4f)\n",
                    j + 1, before[j], held[j], held[j] - before[j], predicted_jump);
        EXPECT_NEAR(before[j], arm[j], 1e-9);                          // exact model before the grasp
        EXPECT_NEAR(held[j], at_sag[j], 1e-6);                         // static balance with the payload
        // At Home the weight predicts the jump up to the sag (~0.016 rad x ~1 N·m/rad).
        EXPECT_NEAR(held[j] - before[j], predicted_jump, 0.025);
        EXPECT_NEAR(after[j], arm[j], 1e-6);                           // released: back to the bare arm
        sag_rad = std::max(sag_rad, std::abs(q_held[j] - robot.home_q_rad[j]));
    }
    EXPECT_GT(sag_rad, 1e-4);  // the controller does not know the payload
    std::printf("[ figure ] sag while holding 0.3 kg at Home: %.3g rad\n", sag_rad);
    EXPECT_GT(std::abs(arm_and_payload[1] - arm[1]), 0.3);  // the check is not vacuous
}

TEST(Grasp, EventsActExactlyAtTheirTimes) {
    const RobotDescription robot = testing::load_jaco();
    const testing::HoldTrajectory hold(robot.home_q_rad, 1.5);
    SimulationOptions options;
    options.report_rate_hz = 1000.0;
    options.friction = false;
    options.payload = PayloadSpec{};
    options.payload_events = {{0.75, true}};
    const SimulationResult result = simulate(robot, hold, options);
    const auto& a = result.truth.acceleration_rad_s2;
    // Up to and including t = 0.75 s (a report at an event time shows the state just before it)
    // the arm holds perfectly still; one millisecond later the payload's weight accelerates it.
    for (std::size_t k = 0; k <= 750; ++k)
        for (std::size_t j = 0; j < 6; ++j) ASSERT_LT(std::abs(a.at(k, j)), 1e-9) << "t = " << result.truth.time_s[k];
    double jolt = 0.0;
    for (std::size_t j = 0; j < 6; ++j) jolt = std::max(jolt, std::abs(a.at(751, j)));
    EXPECT_GT(jolt, 0.1);
}

}  // namespace
}  // namespace estbench
