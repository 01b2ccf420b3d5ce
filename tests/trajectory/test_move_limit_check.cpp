// A too-fast move names every joint over a limit, and one duration that satisfies them all.
#include "trajectory/move_limit_check.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

TEST(MoveLimitCheck, NamesEveryViolatingJointAndTheDurationForAll) {
    // 1 s moves of 1, 0.1 and 0.5 rad; speed limits 0.6 rad/s each, acceleration limit 1 rad/s^2.
    // Peaks: speed 15/8 dq (1.875, 0.1875, 0.9375); acceleration 10/sqrt 3 dq (5.77, 0.577, 2.89).
    const MoveLimitCheck check = check_move_limits({0, 0, 0}, {1.0, 0.1, -0.5}, 1.0, {0.6, 0.6, 0.6}, 1.0, 1e-6);
    ASSERT_EQ(check.violations.size(), 2u);
    EXPECT_EQ(check.violations[0].joint, 0u);
    EXPECT_TRUE(check.violations[0].over_speed);
    EXPECT_TRUE(check.violations[0].over_acceleration);
    EXPECT_NEAR(check.violations[0].peak_speed_rad_s, 1.875, 1e-12);
    EXPECT_NEAR(check.violations[0].peak_acceleration_rad_s2, 10.0 / std::sqrt(3.0), 1e-12);
    EXPECT_EQ(check.violations[1].joint, 2u);
    EXPECT_TRUE(check.violations[1].over_speed);
    EXPECT_TRUE(check.violations[1].over_acceleration);
    // Joint 1 needs max(15/8 / 0.6, sqrt(10/sqrt 3)) = max(3.125, 2.403) = 3.125 s.
    EXPECT_NEAR(check.shortest_duration_s, 3.125, 1e-6);
    // And that duration passes every joint.
    EXPECT_TRUE(check_move_limits({0, 0, 0}, {1.0, 0.1, -0.5}, check.shortest_duration_s, {0.6, 0.6, 0.6}, 1.0, 1e-6)
                    .violations.empty());
}

TEST(MoveLimitCheck, AppliesTheAccelerationLimitToAGivenDuration) {
    // Within the speed limit (15/8 * 0.2 / 0.5 = 0.75 < 1) but 10/sqrt 3 * 0.2 / 0.25 = 4.62 rad/s^2
    // is above 200 deg/s^2 = 3.49 rad/s^2: needs sqrt(10/sqrt 3 * 0.2 / 3.49) = 0.575 s.
    const double limit = 200.0 * 3.141592653589793 / 180.0;
    const MoveLimitCheck check = check_move_limits({0.0}, {0.2}, 0.5, {1.0}, limit, 0.01);
    ASSERT_EQ(check.violations.size(), 1u);
    EXPECT_FALSE(check.violations[0].over_speed);
    EXPECT_TRUE(check.violations[0].over_acceleration);
    EXPECT_NEAR(check.shortest_duration_s, 0.58, 1e-12);
}

}  // namespace
}  // namespace estbench
