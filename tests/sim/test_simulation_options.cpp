// simulate(): report times, joint names, determinism, and clear errors for options it cannot run.
#include "sim/simulation.hpp"
#include "sim_fixtures.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace estbench {
namespace {

SimulationOptions quick() {
    SimulationOptions options;
    options.report_rate_hz = 300.0;
    return options;
}

TEST(SimulationOptions, ReportsAtExactTimesWithUrdfJointNames) {
    const RobotDescription robot = testing::load_jaco();
    const testing::CosineSwing swing(robot.home_q_rad, std::vector<double>(6, 0.1), std::vector<double>(6, 0.5), 0.5);
    const SimulationResult result = simulate(robot, swing, quick());
    ASSERT_EQ(result.truth.sample_count(), 151u);  // k / 300 for k = 0 .. 150
    for (std::size_t k = 0; k < result.truth.sample_count(); ++k) EXPECT_EQ(result.truth.time_s[k], double(k) / 300.0);
    EXPECT_EQ(result.truth.joint_names.front(), "j2n6s300_joint_1");
    EXPECT_EQ(result.truth.joint_names.back(), "j2n6s300_joint_6");
    EXPECT_FALSE(result.truth.has_variances());
    EXPECT_EQ(result.applied_torque_nm.sample_count(), 151u);
    EXPECT_EQ(result.reference_q_rad.at(150, 0), robot.home_q_rad[0] + 0.1 * (1 - std::cos(2 * M_PI * 0.5 * 0.5)));
    EXPECT_GT(result.integrator_steps, 0);
    EXPECT_GT(result.wall_time_s, 0.0);
    EXPECT_TRUE(result.mechanical_energy_j.empty());
    // Starts on the reference.
    for (std::size_t j = 0; j < 6; ++j) EXPECT_EQ(result.truth.position_rad.at(0, j), robot.home_q_rad[j]);
}

TEST(SimulationOptions, SameInputsGiveTheSameBytes) {
    const RobotDescription robot = testing::load_jaco();
    const testing::CosineSwing swing(robot.home_q_rad, std::vector<double>(6, 0.2), std::vector<double>(6, 0.7), 1.0);
    SimulationOptions options = quick();
    options.payload = PayloadSpec{};
    options.payload_events = {{0.3, true}, {0.6, false}};
    const SimulationResult a = simulate(robot, swing, options);
    const SimulationResult b = simulate(robot, swing, options);
    for (const auto& [x, y] : {std::pair{&a.truth.position_rad, &b.truth.position_rad},
                               {&a.truth.velocity_rad_s, &b.truth.velocity_rad_s},
                               {&a.truth.acceleration_rad_s2, &b.truth.acceleration_rad_s2},
                               {&a.applied_torque_nm, &b.applied_torque_nm}}) {
        ASSERT_EQ(x->data.size(), y->data.size());
        EXPECT_EQ(std::memcmp(x->data.data(), y->data.data(), x->data.size() * sizeof(double)), 0);
    }
    EXPECT_EQ(a.integrator_steps, b.integrator_steps);
}

void expect_error(const RobotDescription& robot, const ReferenceTrajectory& reference, const SimulationOptions& options,
                  const std::string& part) {
    try {
        simulate(robot, reference, options);
        ADD_FAILURE() << "no error; expected '" << part << "'";
    } catch (const SimulationError& error) {
        EXPECT_NE(std::string(error.what()).find(part), std::string::npos) << error.what();
    }
}

TEST(SimulationOptions, BadOptionsAreClearErrors) {
    const RobotDescription robot = testing::load_jaco();
    const testing::HoldTrajectory hold(robot.home_q_rad, 1.0);
    const testing::HoldTrajectory three_joints({0.0, 0.0, 0.0}, 1.0);
    expect_error(robot, three_joints, quick(), "3 joints but robot 'j2n6s300' has 6");
    SimulationOptions o = quick();
    o.report_rate_hz = 0.0;
    expect_error(robot, hold, o, "report_rate_hz");
    o = quick();
    o.accuracy = 2.0;
    expect_error(robot, hold, o, "accuracy");
    o = quick();
    o.initial_q_rad = {1.0};
    expect_error(robot, hold, o, "initial_q_rad has 1 values, expected 6");
    o = quick();
    o.payload_events = {{0.5, true}};
    expect_error(robot, hold, o, "without a payload");
    o.payload = PayloadSpec{};
    o.payload_events = {{0.5, true}, {0.6, true}};
    expect_error(robot, hold, o, "already held");
    o.payload_events = {{0.5, false}};
    expect_error(robot, hold, o, "no payload is held");
    o.payload_events = {{0.5, true}, {0.4, false}};
    expect_error(robot, hold, o, "sorted");
    o.payload_events = {{1.5, true}};
    expect_error(robot, hold, o, "within [0, duration]");
    o.payload_events = {};
    o.payload->mass_kg = 0.0;
    expect_error(robot, hold, o, "payload: mass");
    o = quick();
    o.friction_compensation = 1.5;
    expect_error(robot, hold, o, "friction_compensation");
}

TEST(SimulationOptions, ZeroDurationMeansTheReferences) {
    const RobotDescription robot = testing::load_jaco();
    const testing::HoldTrajectory hold(robot.home_q_rad, 0.2);
    SimulationOptions options = quick();
    options.duration_s = 0.0;
    EXPECT_EQ(simulate(robot, hold, options).truth.time_s.back(), 0.2);
    options.duration_s = 0.1;
    EXPECT_EQ(simulate(robot, hold, options).truth.time_s.back(), 0.1);
}

TEST(SimulationOptions, DurationRoundedBelowAReportTimeKeepsThatReport) {
    const RobotDescription robot = testing::load_jaco();
    const testing::HoldTrajectory hold(robot.home_q_rad, 1.0);
    SimulationOptions options;
    options.report_rate_hz = 10.0;
    options.duration_s = 0.7 - 0.4;  // 0.29999999999999993, as a sum of segment times can be
    const SimulationResult result = simulate(robot, hold, options);
    ASSERT_EQ(result.truth.sample_count(), 4u);
    EXPECT_EQ(result.truth.time_s.back(), 3.0 / 10.0);
    for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(result.truth.position_rad.at(3, j), robot.home_q_rad[j], 1e-9);
}

}  // namespace
}  // namespace estbench
