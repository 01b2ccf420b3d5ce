// The truth's u-dot is the realized acceleration of the simulated state: at exact integrator step
// ends it agrees with a central difference of the simulated u; between step ends (dense reports)
// q, u and u-dot agree with a run whose steps end at every report.
#include "sim/simulation.hpp"
#include "trajectory/joint_segment_trajectory.hpp"
#include "sim_fixtures.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace estbench {
namespace {

struct Case {
    const char* name;
    IntegratorKind integrator;
    bool friction;
    double report_rate_hz;
    double duration_s;
    double skip_s;  // start of the compared window
};

SimulationOptions options_for(const Case& c) {
    SimulationOptions options;
    options.integrator = c.integrator;
    options.friction = c.friction;
    options.report_rate_hz = c.report_rate_hz;
    options.duration_s = c.duration_s;
    options.accuracy = 1e-10;
    options.report_at_step_ends = true;
    return options;
}

testing::CosineSwing swing(const RobotDescription& robot) {
    return testing::CosineSwing(robot.home_q_rad, {0.25, 0.2, 0.25, 0.3, 0.3, 0.3}, {0.35, 0.4, 0.45, 0.5, 0.55, 0.6},
                                2.0);
}

class TruthAcceleration : public ::testing::TestWithParam<Case> {};

// With reports at exact step ends, u-dot is the integrator's own realized acceleration at the
// step end. A fourth-order central difference of u (truncation error h^4/30 u^(5)) must agree.
// Without friction the motion is smooth and 1 kHz suffices. The smoothed Coulomb friction
// switches within ~10 ms at each velocity reversal (u^(5) ~ 1e10 rad/s^6 on the light wrist),
// where a 1 kHz difference is off by ~1e-4 rad/s^2, so with friction the check runs at 10 kHz;
// and the arm starts at rest, where the Coulomb term is steepest and the wrist has a 0.2 ms mode
// (slope 3 N·m·s/rad on 1.1e-3 kg·m²): the first 20 ms are left out.
TEST_P(TruthAcceleration, AgreesWithCentralDifferenceOfVelocityAtStepEnds) {
    const Case c = GetParam();
    const RobotDescription robot = testing::load_jaco();
    const auto reference = swing(robot);
    const SimulationResult result = simulate(robot, reference, options_for(c));
    const KinematicSeries& truth = result.truth;
    ASSERT_EQ(truth.sample_count(), std::size_t(std::lround(c.duration_s * c.report_rate_hz)) + 1);
    const double h = 1.0 / c.report_rate_hz;
    double worst = 0.0, peak = 0.0;
    const auto& u = truth.velocity_rad_s;
    for (std::size_t k = 2; k + 2 < truth.sample_count(); ++k) {
        if (truth.time_s[k] < c.skip_s) continue;
        for (std::size_t j = 0; j < truth.joint_count(); ++j) {
            const double difference =
                (u.at(k - 2, j) - 8 * u.at(k - 1, j) + 8 * u.at(k + 1, j) - u.at(k + 2, j)) / (12 * h);
            worst = std::max(worst, std::abs(difference - truth.acceleration_rad_s2.at(k, j)));
            peak = std::max(peak, std::abs(truth.acceleration_rad_s2.at(k, j)));
        }
    }
    std::printf("[ figure ] %s: max |udot - central difference of u| = %.3g rad/s^2 (peak |udot| %.3g, %ld steps)\n",
                c.name, worst, peak, result.integrator_steps);
    EXPECT_LT(worst, 1e-6);
    EXPECT_GT(peak, 1.0);  // the motion is not trivial
}

INSTANTIATE_TEST_SUITE_P(
    Integrators, TruthAcceleration,
    ::testing::Values(Case{"runge_kutta_merson", IntegratorKind::runge_kutta_merson, false, 1000.0, 2.0, 0.0},
                      Case{"cpodes_bdf", IntegratorKind::cpodes_bdf, false, 1000.0, 2.0, 0.0},
                      Case{"cpodes_bdf_friction_10kHz", IntegratorKind::cpodes_bdf, true, 10000.0, 1.0, 0.02}),
    [](const auto& info) { return std::string(info.param.name); });

// Dense reports (the default) interpolate q and u inside integrator steps and realize u-dot
// there; they must agree with reports at step ends to the integrator's accuracy.
class DenseReports : public ::testing::TestWithParam<IntegratorKind> {};

TEST_P(DenseReports, MatchStepEndReports) {
    const RobotDescription robot = testing::load_jaco();
    const auto reference = swing(robot);
    const SimulationOptions at_step_ends = options_for({"", GetParam(), true, 1000.0, 2.0, 0.0});
    SimulationOptions dense = at_step_ends;
    dense.report_at_step_ends = false;
    const SimulationResult a = simulate(robot, reference, at_step_ends);
    const SimulationResult b = simulate(robot, reference, dense);
    ASSERT_EQ(a.truth.sample_count(), b.truth.sample_count());
    double dq = 0, du = 0, da = 0;
    for (std::size_t i = 0; i < a.truth.position_rad.data.size(); ++i) {
        dq = std::max(dq, std::abs(a.truth.position_rad.data[i] - b.truth.position_rad.data[i]));
        du = std::max(du, std::abs(a.truth.velocity_rad_s.data[i] - b.truth.velocity_rad_s.data[i]));
        da = std::max(da, std::abs(a.truth.acceleration_rad_s2.data[i] - b.truth.acceleration_rad_s2.data[i]));
    }
    std::printf("[ figure ] dense vs step-end reports differ by q %.3g rad, u %.3g rad/s, udot %.3g rad/s^2 "
                "(%ld vs %ld steps)\n",
                dq, du, da, b.integrator_steps, a.integrator_steps);
    EXPECT_LT(dq, 1e-8);
    EXPECT_LT(du, 1e-7);
    EXPECT_LT(da, 1e-5);
    for (std::size_t k = 0; k < b.truth.sample_count(); ++k) EXPECT_EQ(b.truth.time_s[k], double(k) / 1000.0);
}

INSTANTIATE_TEST_SUITE_P(Integrators, DenseReports,
                         ::testing::Values(IntegratorKind::cpodes_bdf, IntegratorKind::runge_kutta_merson),
                         [](const auto& info) {
                             return std::string(info.param == IntegratorKind::cpodes_bdf ? "cpodes_bdf"
                                                                                         : "runge_kutta_merson");
                         });

// AccelerationReports::interpolated: the same steps, the same q and u, and u-dot within a
// stated bound of the realized one. Measured on the 10 s pick-and-place motion of
// benchmarks/simulation: the error is largest where a minimum-jerk segment starts or ends, whose
// jerk jump puts a kink in u-dot that a cubic through neighbouring step ends rounds off.
TEST(TruthAcceleration, InterpolatedAccelerationsStayNearRealizedOnes) {
    const RobotDescription robot = testing::load_jaco();
    using testing::offset;
    const std::vector<double> home = robot.home_q_rad;
    const auto above_pick = offset(home, {0.6, -0.3, 0.4, 0.0, 0.3, 0.5});
    const auto pick = offset(above_pick, {0.0, -0.15, -0.2, 0.0, 0.1, 0.0});
    const auto above_place = offset(home, {0.0, -0.3, 0.4, 0.3, 0.3, -0.2});
    const auto place = offset(above_place, {0.0, -0.15, -0.2, 0.0, 0.1, 0.0});
    const JointSegmentTrajectory motion(home, {{above_pick, 2.0}, {pick, 1.0}, {pick, 1.0}, {above_pick, 1.0},
                                               {above_place, 2.0}, {place, 0.7}, {place, 0.8}, {home, 1.5}});
    SimulationOptions realized;
    realized.report_rate_hz = 1000.0;
    realized.payload = PayloadSpec{};
    realized.payload_events = {{3.5, true}, {8.1, false}};
    SimulationOptions interpolated = realized;
    interpolated.acceleration_reports = AccelerationReports::interpolated;
    const SimulationResult a = simulate(robot, motion, realized);
    const SimulationResult b = simulate(robot, motion, interpolated);
    ASSERT_EQ(a.integrator_steps, b.integrator_steps);
    EXPECT_EQ(a.truth.position_rad.data, b.truth.position_rad.data);
    EXPECT_EQ(a.truth.velocity_rad_s.data, b.truth.velocity_rad_s.data);
    const double da = testing::max_abs_difference(a.truth.acceleration_rad_s2.data, b.truth.acceleration_rad_s2.data);
    const double dtau = testing::max_abs_difference(a.applied_torque_nm.data, b.applied_torque_nm.data);
    const double peak = testing::max_abs(a.truth.acceleration_rad_s2.data);
    std::printf("[ figure ] interpolated vs realized u-dot: max difference %.3g rad/s^2 (peak |udot| %.3g), torque "
                "%.3g N·m, %ld steps\n",
                da, peak, dtau, a.integrator_steps);
    EXPECT_LT(da, 3e-3);
    EXPECT_LT(dtau, 3e-3);
}

}  // namespace
}  // namespace estbench
