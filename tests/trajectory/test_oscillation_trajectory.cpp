// Oscillation trajectories: exact sinusoid derivatives, a start and an end at rest, smooth ramps.
#include "trajectory/oscillation_trajectory.hpp"
#include "trajectory/trajectory_error.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace estbench {
namespace {

constexpr double kTwoPi = 6.283185307179586;

struct Sample {
    std::vector<double> q, qd, qdd;
};

Sample at(const ReferenceTrajectory& trajectory, double t_s) {
    const std::size_t n = trajectory.joint_count();
    Sample s{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
    trajectory.evaluate(t_s, s.q.data(), s.qd.data(), s.qdd.data());
    return s;
}

OscillationTrajectory two_sinusoids() {
    return OscillationTrajectory({{1.0, 0.3, constant_phase_law(0.25, 0.4)},
                                  {-0.5, 0.1, constant_phase_law(0.6, 0.0)}},
                                 12.0, 1.0, 1.5);
}

TEST(OscillationTrajectory, SinusoidDerivativesAreExactBetweenTheRamps) {
    const auto trajectory = two_sinusoids();
    for (double t_s : {1.0, 3.3, 7.9, 10.5}) {
        const Sample s = at(trajectory, t_s);
        const double w0 = kTwoPi * 0.25, phase0 = w0 * t_s + 0.4;
        EXPECT_NEAR(s.q[0], 1.0 + 0.3 * std::sin(phase0), 1e-15);
        EXPECT_NEAR(s.qd[0], 0.3 * w0 * std::cos(phase0), 1e-15);
        EXPECT_NEAR(s.qdd[0], -0.3 * w0 * w0 * std::sin(phase0), 1e-15);
        const double w1 = kTwoPi * 0.6, phase1 = w1 * t_s;
        EXPECT_NEAR(s.qd[1], 0.1 * w1 * std::cos(phase1), 1e-15);
        EXPECT_NEAR(s.qdd[1], -0.1 * w1 * w1 * std::sin(phase1), 1e-15);
    }
}

TEST(OscillationTrajectory, StartsAndEndsAtRestAtTheOffsets) {
    const auto trajectory = two_sinusoids();
    for (double t_s : {0.0, 12.0}) {
        const Sample s = at(trajectory, t_s);
        EXPECT_NEAR(s.q[0], 1.0, 1e-15);
        EXPECT_NEAR(s.q[1], -0.5, 1e-15);
        for (std::size_t j = 0; j < 2; ++j) {
            EXPECT_NEAR(s.qd[j], 0.0, 1e-15);
            EXPECT_NEAR(s.qdd[j], 0.0, 1e-15);
        }
    }
    // The envelope and its first two derivatives vanish at the start, so the speed grows as t^2:
    // qd ~ r'(t) A sin(phi0) = 30 t^2 / ramp^3 * 0.3 sin(0.4) near t = 0 (ramp-in 1 s).
    const double t_s = 1e-4;
    EXPECT_NEAR(at(trajectory, t_s).qd[0], 30 * t_s * t_s * 0.3 * std::sin(0.4), 1e-10);
}

TEST(OscillationTrajectory, RampDerivativesAgreeWithCentralDifferences) {
    const auto trajectory = two_sinusoids();
    const double h = 1e-5;
    for (double t_s : {0.2, 0.5, 0.95, 10.7, 11.2, 11.9}) {
        const Sample s = at(trajectory, t_s), before = at(trajectory, t_s - h),
                     after = at(trajectory, t_s + h);
        for (std::size_t j = 0; j < 2; ++j) {
            EXPECT_NEAR(s.qd[j], (after.q[j] - before.q[j]) / (2 * h), 1e-8) << t_s;
            EXPECT_NEAR(s.qdd[j], (after.qd[j] - before.qd[j]) / (2 * h), 1e-7) << t_s;
        }
    }
}

TEST(OscillationTrajectory, ContinuousWhereTheRampsMeetThePlateau) {
    const auto trajectory = two_sinusoids();
    for (double t_s : {1.0, 10.5}) {
        const Sample before = at(trajectory, t_s - 1e-9), after = at(trajectory, t_s + 1e-9);
        EXPECT_NEAR(before.qd[0], after.qd[0], 1e-8);
        EXPECT_NEAR(before.qdd[0], after.qdd[0], 1e-7);
    }
}

TEST(OscillationTrajectory, ChirpDerivativesAgreeWithCentralDifferences) {
    const OscillationTrajectory chirp(
        {{0.2, 0.05, chirp_phase_law(FrequencySweep::linear, 0.1, 1.5, 10.0, 0.0)},
         {0.0, 0.04, chirp_phase_law(FrequencySweep::exponential, 0.1, 1.5, 10.0, 1.0)}},
        10.0, 0.8, 0.8);
    const double h = 1e-5;
    for (double t_s : {0.4, 2.0, 5.5, 9.0, 9.7}) {
        const Sample s = at(chirp, t_s), before = at(chirp, t_s - h), after = at(chirp, t_s + h);
        for (std::size_t j = 0; j < 2; ++j) {
            EXPECT_NEAR(s.qd[j], (after.q[j] - before.q[j]) / (2 * h), 1e-8) << t_s;
            EXPECT_NEAR(s.qdd[j], (after.qd[j] - before.qd[j]) / (2 * h), 1e-7) << t_s;
        }
    }
    // On the plateau the velocity is A phi' cos(phi) exactly.
    const double t_s = 5.0;
    const ScalarMotion phi = chirp.joints()[0].phase.evaluate(t_s);
    EXPECT_NEAR(at(chirp, t_s).qd[0], 0.05 * phi.velocity * std::cos(phi.position), 1e-15);
}

TEST(OscillationTrajectory, HoldsAtRestAfterTheEnd) {
    const OscillationTrajectory no_ramp_out({{0.0, 0.2, constant_phase_law(0.3, 0.0)}}, 5.0, 1.0, 0.0);
    const Sample end = at(no_ramp_out, 5.0), later = at(no_ramp_out, 9.0);
    EXPECT_DOUBLE_EQ(end.q[0], later.q[0]);
    EXPECT_EQ(later.qd[0], 0.0);
    EXPECT_EQ(later.qdd[0], 0.0);
}

TEST(OscillationTrajectory, RefusesRampsLongerThanTheMotion) {
    EXPECT_THROW(OscillationTrajectory({{0.0, 0.1, constant_phase_law(1.0, 0.0)}}, 2.0, 1.5, 1.0),
                 TrajectoryError);
    EXPECT_THROW(OscillationTrajectory({}, 2.0, 0.0, 0.0), TrajectoryError);
    EXPECT_THROW(OscillationTrajectory({{0.0, 0.1, constant_phase_law(1.0, 0.0)}}, 0.0, 0.0, 0.0),
                 TrajectoryError);
}

}  // namespace
}  // namespace estbench
