// ChainDynamics, the arm's equations of motion computed without Simbody: against closed-form
// dynamics (a pendulum under gravity, a planar two-link arm), and end to end against Simbody's
// own realize, the reference: a whole simulation reports the same u-dot and torques either way.
#include "sim/chain_dynamics.hpp"
#include "sim/simulation.hpp"
#include "trajectory/joint_segment_trajectory.hpp"
#include "sim_fixtures.hpp"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace estbench {
namespace {

using sim_detail::ChainBody;
using sim_detail::ChainDynamics;

// A body of mass m whose centre of mass is `l` along its x axis, inertia `izz_com` about its
// centre of mass around z (the joint axis) and some other inertia off that axis.
ChainBody rod(int parent, double m, double l, double izz_com, double joint_x_m) {
    ChainBody b;
    b.parent = parent;
    b.p_parent_fixed_m = Eigen::Vector3d(joint_x_m, 0, 0);
    b.mass_kg = m;
    b.com_m = Eigen::Vector3d(l, 0, 0);
    const Eigen::Matrix3d com_inertia = Eigen::Vector3d(0.3 * izz_com, 0.8 * izz_com, izz_com).asDiagonal();
    // About the body origin: parallel-axis shift by the centre of mass.
    b.inertia_about_origin_kg_m2 = com_inertia + m * (l * l * Eigen::Matrix3d::Identity() - b.com_m * b.com_m.transpose());
    return b;
}

TEST(ChainDynamics, PendulumUnderGravity) {
    // Joint axis horizontal: F turned +90 deg about the ground x, so the joint's z is the ground's
    // -y and the centre of mass is at height l sin q: I_o qdd = tau - m g l cos q.
    const double m = 1.7, l = 0.35, izz = 0.02, g = 9.80665;
    ChainBody b = rod(-1, m, l, izz, 0.0);
    b.R_parent_fixed = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
    ChainDynamics chain({b}, g);
    const double io = izz + m * l * l;
    for (const double q : {-2.0, -0.4, 0.0, 0.9, 2.5}) {
        chain.set_configuration(&q);
        const double u = 1.3, udot = -0.7;
        double tau = 0;
        chain.inverse_dynamics(&u, &udot, &tau);
        EXPECT_NEAR(tau, io * udot + m * g * l * std::cos(q), 1e-13);
        const double applied = 0.25;
        double a = 0;
        chain.forward_dynamics(&u, &applied, &a);
        EXPECT_NEAR(a, (applied - m * g * l * std::cos(q)) / io, 1e-13);
    }
}

TEST(ChainDynamics, PlanarTwoLinkArmMatchesTheTextbookEquations) {
    // Both joints about the ground z (gravity along -z does no work): the classic two-link arm.
    const double m1 = 2.0, c1 = 0.2, i1 = 0.03, l1 = 0.45, m2 = 1.2, c2 = 0.15, i2 = 0.01;
    ChainDynamics chain({rod(-1, m1, c1, i1, 0.0), rod(0, m2, c2, i2, l1)}, 9.80665);
    const double q[2] = {0.4, -1.1}, u[2] = {0.8, -1.5}, udot[2] = {2.0, 0.5};
    chain.set_configuration(q);
    const double cos2 = std::cos(q[1]), h = -m2 * l1 * c2 * std::sin(q[1]);
    const double M11 = i1 + m1 * c1 * c1 + i2 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * cos2);
    const double M12 = i2 + m2 * (c2 * c2 + l1 * c2 * cos2), M22 = i2 + m2 * c2 * c2;
    const Eigen::MatrixXd& M = chain.mass_matrix();
    EXPECT_NEAR(M(0, 0), M11, 1e-14);
    EXPECT_NEAR(M(0, 1), M12, 1e-14);
    EXPECT_NEAR(M(1, 0), M12, 1e-14);
    EXPECT_NEAR(M(1, 1), M22, 1e-14);
    double tau[2];
    chain.inverse_dynamics(u, udot, tau);
    EXPECT_NEAR(tau[0], M11 * udot[0] + M12 * udot[1] + h * (2 * u[0] * u[1] + u[1] * u[1]), 1e-13);
    EXPECT_NEAR(tau[1], M12 * udot[0] + M22 * udot[1] - h * u[0] * u[0], 1e-13);
    double back[2];
    chain.forward_dynamics(u, tau, back);
    EXPECT_NEAR(back[0], udot[0], 1e-12);
    EXPECT_NEAR(back[1], udot[1], 1e-12);
}

TEST(ChainDynamics, BranchesDoNotCouple) {
    // Two rods on one base rod: the branches' mass-matrix entry is zero, whatever came before.
    ChainDynamics chain({rod(-1, 1.0, 0.2, 0.01, 0.0), rod(0, 0.5, 0.1, 0.002, 0.4), rod(0, 0.7, 0.1, 0.003, 0.3)},
                        0.0);
    const double q[3] = {0.3, 0.6, -0.2};
    chain.set_configuration(q);
    const Eigen::MatrixXd M = chain.mass_matrix();
    EXPECT_EQ(M(1, 2), 0.0);
    EXPECT_EQ(M(2, 1), 0.0);
    EXPECT_NEAR(M(2, 2), 0.003 + 0.7 * 0.01, 1e-15);
    EXPECT_GT(M.llt().matrixL()(2, 2), 0.0);  // positive definite
}

// The shipped Jaco2 tracking a pick and place with the payload picked up and put down, every
// report inside a step: u-dot from ChainDynamics against Simbody realizing the same states.
struct EndToEnd {
    const char* name;
    bool control, friction, gravity, payload;
};

class ChainDynamicsAgainstSimbody : public ::testing::TestWithParam<EndToEnd> {};

TEST_P(ChainDynamicsAgainstSimbody, SameAccelerationsAndTorquesAtEveryReport) {
    const EndToEnd& c = GetParam();
    const RobotDescription robot = testing::load_jaco();
    using testing::offset;
    const std::vector<double> home = robot.home_q_rad;
    const auto pick = offset(home, {0.6, -0.45, 0.2, 0.0, 0.4, 0.5});
    const auto place = offset(home, {0.0, -0.45, 0.2, 0.3, 0.4, -0.2});
    const JointSegmentTrajectory motion(home, {{pick, 1.5}, {pick, 0.5}, {place, 1.5}, {home, 1.0}});
    SimulationOptions computed;
    computed.report_rate_hz = 2000.0;
    computed.control = c.control;
    computed.friction = c.friction;
    computed.gravity = c.gravity;
    if (c.payload) {
        computed.payload = PayloadSpec{0.8, 0.03, 0.1, {0.01, 0.0, 0.05}};
        computed.payload_events = {{1.7, true}, {3.6, false}};
    }
    if (!c.control) computed.duration_s = 1.5;
    SimulationOptions simbody = computed;
    simbody.acceleration_reports = AccelerationReports::realized_by_simbody;
    const SimulationResult a = simulate(robot, motion, computed);
    const SimulationResult b = simulate(robot, motion, simbody);
    ASSERT_EQ(a.integrator_steps, b.integrator_steps);
    EXPECT_EQ(a.truth.position_rad.data, b.truth.position_rad.data);
    EXPECT_EQ(a.truth.velocity_rad_s.data, b.truth.velocity_rad_s.data);
    ASSERT_EQ(a.applied_torque_nm.data.size(), b.applied_torque_nm.data.size());
    const double da = testing::max_abs_difference(a.truth.acceleration_rad_s2.data, b.truth.acceleration_rad_s2.data);
    const double dtau = testing::max_abs_difference(a.applied_torque_nm.data, b.applied_torque_nm.data);
    const double peak_a = testing::max_abs(b.truth.acceleration_rad_s2.data);
    const double peak_tau = testing::max_abs(b.applied_torque_nm.data);
    std::printf("[ figure ] %s: ChainDynamics vs Simbody realize over %zu reports: u-dot %.3g rad/s^2 (peak %.3g), "
                "torque %.3g N·m (peak %.3g)\n",
                c.name, a.truth.sample_count(), da, peak_a, dtau, peak_tau);
    EXPECT_GT(peak_a, 0.1);
    EXPECT_LT(da, 1e-9);
    EXPECT_LT(dtau, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Cases, ChainDynamicsAgainstSimbody,
                         ::testing::Values(EndToEnd{"tracking", true, true, true, false},
                                           EndToEnd{"tracking_with_payload", true, true, true, true},
                                           EndToEnd{"tracking_without_friction", true, false, true, false},
                                           EndToEnd{"free_swing", false, true, true, false},
                                           EndToEnd{"tracking_without_gravity", true, true, false, true}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace estbench
