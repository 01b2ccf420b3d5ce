// The joint path through IK knots: the spline reproduces a smooth joint function of u, and qd,
// qdd follow the chain rule; the timing keeps every joint within its limits, and a shorter
// duration would not.
#include "trajectory/joint_path_trajectory.hpp"
#include "trajectory/path_timing.hpp"
#include "trajectory/trajectory_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

// Joint 1: 0.5 sin(2 pi u), joint 2: 0.2 u^2, at 101 knots.
std::vector<std::vector<double>> knots() {
    std::vector<std::vector<double>> q;
    for (int k = 0; k <= 100; ++k) {
        const double u = k / 100.0;
        q.push_back({0.5 * std::sin(2.0 * 3.141592653589793 * u), 0.2 * u * u});
    }
    return q;
}

TEST(JointPathTrajectory, FollowsTheKnotFunctionWithChainRuleDerivatives) {
    const SmoothTimeLaw law(5.0, 1.0);
    const JointPathTrajectory path(knots(), law);
    double q[2], qd[2], qdd[2];
    for (double t : {0.0, 0.4, 1.3, 2.5, 3.9, 5.0}) {
        path.evaluate(t, q, qd, qdd);
        const ScalarMotion u = law.evaluate(t);
        const double w = 2.0 * 3.141592653589793;
        EXPECT_NEAR(q[0], 0.5 * std::sin(w * u.position), 1e-6) << t;
        EXPECT_NEAR(q[1], 0.2 * u.position * u.position, 1e-6) << t;
        EXPECT_NEAR(qd[0], 0.5 * w * std::cos(w * u.position) * u.velocity, 1e-4) << t;
        EXPECT_NEAR(qdd[1], 0.4 * u.velocity * u.velocity + 0.4 * u.position * u.acceleration, 1e-3) << t;
    }
    path.evaluate(0.0, q, qd, qdd);
    EXPECT_EQ(qd[0], 0.0);
    path.evaluate(5.0, q, qd, qdd);
    EXPECT_NEAR(qd[0], 0.0, 1e-15);
}

TEST(PathTiming, ShortestDurationIsWithinTheLimitsAndOneStepShorterIsNot) {
    PathLimits limits;
    limits.speed_limit_rad_s = {0.6, 0.8};
    limits.speed_limit_fraction = 0.9;
    limits.acceleration_limit_rad_s2 = 3.0;
    limits.rounding_s = 0.01;
    const PathTiming timing = shortest_path_timing(knots(), limits);
    EXPECT_TRUE(path_within_limits(timing, limits, limits.speed_limit_fraction));
    // Joint 1 needs at least max|q'| / (0.9 * 0.6) = pi / 0.54 = 5.8 s of cruise alone.
    EXPECT_GT(timing.trajectory->duration_s(), 3.141592653589793 / 0.54);
    const PathTiming shorter = path_timing_for_duration(knots(), timing.trajectory->duration_s() - 0.02, limits);
    EXPECT_FALSE(path_within_limits(shorter, limits, limits.speed_limit_fraction));
    // The peaks reported are the trajectory's own.
    const std::vector<JointExtremes> scan = scan_trajectory(*timing.trajectory, 1000.0);
    EXPECT_DOUBLE_EQ(timing.peaks[0].peak_speed_rad_s, scan[0].peak_speed_rad_s);
}

}  // namespace
}  // namespace estbench
