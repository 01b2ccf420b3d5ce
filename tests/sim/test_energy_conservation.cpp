// With no control and no friction the arm swings freely under gravity: kinetic plus potential
// energy stays constant to the integrator's accuracy (relative local error 1e-8 per step here:
// the drift bounds below are 5e-7 (Runge-Kutta-Merson) and 5e-6 (CPodes) of the 20 J total).
// With friction it can only decrease.
#include "sim/simulation.hpp"
#include "sim_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace estbench {
namespace {

SimulationOptions free_swing(const RobotDescription& robot) {
    SimulationOptions options;
    options.control = false;
    options.friction = false;
    options.record_energy = true;
    options.report_rate_hz = 200.0;
    options.duration_s = 3.0;
    options.initial_q_rad = robot.home_q_rad;  // not an equilibrium: the arm falls and swings
    options.initial_qd_rad_s = {0.3, 0.0, -0.2, 0.5, 0.0, 1.0};
    return options;
}

double max_drift_j(const SimulationResult& result) {
    double drift = 0.0;
    for (double e : result.mechanical_energy_j) drift = std::max(drift, std::abs(e - result.mechanical_energy_j.front()));
    return drift;
}

double swing_rad(const SimulationResult& result) {
    double range = 0.0;
    for (std::size_t j = 0; j < result.truth.joint_count(); ++j) {
        const auto q = result.truth.position_rad.column(j);
        range = std::max(range, *std::max_element(q.begin(), q.end()) - *std::min_element(q.begin(), q.end()));
    }
    return range;
}

struct Case {
    const char* name;
    IntegratorKind integrator;
    double accuracy;
    double bound_j;
    bool payload;
};

class EnergyConservation : public ::testing::TestWithParam<Case> {};

TEST_P(EnergyConservation, FreeSwingKeepsItsEnergy) {
    const Case c = GetParam();
    const RobotDescription robot = testing::load_jaco();
    const testing::HoldTrajectory unused(robot.home_q_rad, 3.0);  // not followed: control is off
    SimulationOptions options = free_swing(robot);
    options.integrator = c.integrator;
    options.accuracy = c.accuracy;
    if (c.payload) {
        options.payload = PayloadSpec{};
        options.payload_events = {{0.0, true}};
    }
    const SimulationResult result = simulate(robot, unused, options);
    ASSERT_EQ(result.mechanical_energy_j.size(), result.truth.sample_count());
    const double drift = max_drift_j(result);
    std::printf("[ figure ] %s: energy %.6f J, max drift %.3g J over 3 s (accuracy %g), swing %.2f rad\n", c.name,
                result.mechanical_energy_j.front(), drift, c.accuracy, swing_rad(result));
    EXPECT_LT(drift, c.bound_j);
    EXPECT_GT(swing_rad(result), 1.0);  // it really swung
    for (double tau : result.applied_torque_nm.data) EXPECT_EQ(tau, 0.0);
}

INSTANTIATE_TEST_SUITE_P(
    Integrators, EnergyConservation,
    ::testing::Values(Case{"runge_kutta_merson", IntegratorKind::runge_kutta_merson, 1e-8, 1e-5, false},
                      Case{"runge_kutta_merson_holding_payload", IntegratorKind::runge_kutta_merson, 1e-8, 1e-5, true},
                      Case{"cpodes_bdf", IntegratorKind::cpodes_bdf, 1e-8, 1e-4, false}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(EnergyConservation, FrictionOnlyDissipates) {
    const RobotDescription robot = testing::load_jaco();
    const testing::HoldTrajectory unused(robot.home_q_rad, 3.0);
    SimulationOptions options = free_swing(robot);
    options.friction = true;
    const SimulationResult result = simulate(robot, unused, options);
    const auto& e = result.mechanical_energy_j;
    for (std::size_t k = 1; k < e.size(); ++k) EXPECT_LE(e[k], e[k - 1] + 1e-6) << "at t = " << result.truth.time_s[k];
    EXPECT_LT(e.back(), e.front() - 0.1);
}

}  // namespace
}  // namespace estbench
