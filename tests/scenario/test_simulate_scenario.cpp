// The scenario -> ground-truth pipeline: the simulated arm follows the scenario's reference,
// reports at the requested rate, and the payload events reach the simulation.
#include "scenario/scenario.hpp"
#include "scenario/scenario_realism.hpp"
#include "scenario_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace estbench {
namespace {

TEST(SimulateScenario, PeriodicToyTracksItsReference) {
    const Scenario s = load_scenario(test::shipped_scenario("periodic_toy"));
    const double rate_hz = 500.0;
    const SimulationResult result = simulate_scenario(s, rate_hz);
    const KinematicSeries& truth = result.truth;
    ASSERT_EQ(truth.joint_count(), 6u);
    ASSERT_EQ(truth.sample_count(), static_cast<std::size_t>(std::llround(s.duration_s * rate_hz)) + 1);
    for (std::size_t k = 0; k < truth.sample_count(); k += 97)
        EXPECT_EQ(truth.time_s[k], static_cast<double>(k) / rate_hz);

    // The arm follows the reference: the controller's model is deliberately imperfect (it does
    // not know everything the simulated arm has), so the light wrist joints lag by up to a degree
    // or so, as a real arm's do; the bounds below leave room for that and fail on a truth that
    // does not follow its reference at all.
    std::vector<double> q(6), qd(6), qdd(6);
    std::vector<double> max_q_error(6, 0.0), squared_qd_error(6, 0.0), squared_qd(6, 0.0);
    for (std::size_t k = 0; k < truth.sample_count(); ++k) {
        s.reference->evaluate(truth.time_s[k], q.data(), qd.data(), qdd.data());
        for (std::size_t j = 0; j < 6; ++j) {
            max_q_error[j] = std::max(max_q_error[j], std::abs(truth.position_rad.at(k, j) - q[j]));
            const double qd_error = truth.velocity_rad_s.at(k, j) - qd[j];
            squared_qd_error[j] += qd_error * qd_error;
            squared_qd[j] += qd[j] * qd[j];
        }
    }
    double overall_max_error = 0.0;
    for (std::size_t j = 0; j < 6; ++j) {
        // Amplitudes are 15 to 30 degrees (0.26 to 0.52 rad): 0.05 rad is a tenth or less.
        EXPECT_LT(max_q_error[j], 0.05) << "joint " << j + 1;
        // The velocity error's RMS is under a fifth of the reference speed's RMS.
        EXPECT_LT(std::sqrt(squared_qd_error[j] / squared_qd[j]), 0.2) << "joint " << j + 1;
        overall_max_error = std::max(overall_max_error, max_q_error[j]);
    }
    EXPECT_NEAR(result.max_tracking_error_rad, overall_max_error, 1e-9);

    // Within the Jaco2's limits.
    const ScenarioRealism realism = summarize_realism(s, result, rate_hz);
    for (const JointRealism& joint : realism.joints) {
        EXPECT_LT(joint.peak_speed_rad_s, joint.speed_limit_rad_s) << joint.joint_name;
        EXPECT_LE(joint.peak_torque_nm, joint.torque_limit_nm) << joint.joint_name;
        EXPECT_GT(joint.peak_torque_nm, 0.0) << joint.joint_name;
    }
}

TEST(SimulateScenario, GraspAddsThePayloadsWeight) {
    // While the hand dwells at the cylinder, the held-still torques before and after the grasp
    // differ by the payload's gravity torques, as gravity_torques predicts.
    const Scenario s = load_scenario(test::shipped_scenario("pick_and_place"));
    ASSERT_EQ(s.payload_events.size(), 2u);
    const double rate_hz = 200.0;
    const SimulationResult result = simulate_scenario(s, rate_hz);
    const double grasp_s = s.payload_events[0].time_s;
    const auto before = static_cast<std::size_t>(std::llround((grasp_s - 0.005) * rate_hz));
    const auto after = static_cast<std::size_t>(std::llround((grasp_s + 0.45) * rate_hz));
    std::vector<double> q(6);
    for (std::size_t j = 0; j < 6; ++j) q[j] = result.truth.position_rad.at(before, j);
    const std::vector<double> empty = gravity_torques(s.robot, q, std::nullopt);
    const std::vector<double> loaded = gravity_torques(s.robot, q, s.payload);
    for (std::size_t j = 1; j < 3; ++j) {  // joints 2 and 3 carry most of the weight
        const double predicted_nm = loaded[j] - empty[j];
        const double simulated_nm =
            result.applied_torque_nm.at(after, j) - result.applied_torque_nm.at(before, j);
        EXPECT_GT(std::abs(predicted_nm), 0.2) << "joint " << j + 1;
        EXPECT_NEAR(simulated_nm, predicted_nm, 0.1 * std::abs(predicted_nm) + 0.02) << "joint " << j + 1;
    }
}

}  // namespace
}  // namespace estbench
