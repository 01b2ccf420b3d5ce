// The minimum-jerk profile: boundary conditions and the closed-form peaks.
#include "trajectory/minimum_jerk.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

TEST(MinimumJerk, StartsAndEndsAtRest) {
    const ScalarMotion start = minimum_jerk_unit(0.0);
    const ScalarMotion end = minimum_jerk_unit(1.0);
    EXPECT_EQ(start.position, 0.0);
    EXPECT_EQ(start.velocity, 0.0);
    EXPECT_EQ(start.acceleration, 0.0);
    EXPECT_DOUBLE_EQ(end.position, 1.0);
    EXPECT_NEAR(end.velocity, 0.0, 1e-14);
    EXPECT_NEAR(end.acceleration, 0.0, 1e-13);
}

TEST(MinimumJerk, ClampsOutsideTheMove) {
    EXPECT_EQ(minimum_jerk_unit(-0.5).position, 0.0);
    EXPECT_DOUBLE_EQ(minimum_jerk_unit(1.5).position, 1.0);
    EXPECT_NEAR(minimum_jerk_unit(1.5).velocity, 0.0, 1e-14);
}

TEST(MinimumJerk, PeakSpeedIsFifteenEighthsOfTheMeanSpeed) {
    const double distance_rad = 1.3;
    const double duration_s = 2.6;
    const ScalarMotion mid = minimum_jerk_move(distance_rad, duration_s, duration_s / 2);
    EXPECT_DOUBLE_EQ(mid.velocity, 15.0 / 8.0 * distance_rad / duration_s);
    EXPECT_DOUBLE_EQ(mid.position, distance_rad / 2);
    EXPECT_NEAR(mid.acceleration, 0.0, 1e-15);
    // No other instant is faster.
    for (int k = 0; k <= 1000; ++k) {
        const double t_s = duration_s * k / 1000.0;
        EXPECT_LE(minimum_jerk_move(distance_rad, duration_s, t_s).velocity, mid.velocity + 1e-15);
    }
}

TEST(MinimumJerk, PeakAccelerationIsTenOverRootThree) {
    const double distance_rad = -0.7;  // moves backwards: signs follow the distance
    const double duration_s = 1.4;
    const double tau_peak = 0.5 - std::sqrt(3.0) / 6.0;
    const ScalarMotion m = minimum_jerk_move(distance_rad, duration_s, tau_peak * duration_s);
    EXPECT_NEAR(m.acceleration,
                kMinimumJerkPeakAccelerationFactor * distance_rad / (duration_s * duration_s), 1e-12);
    EXPECT_NEAR(kMinimumJerkPeakAccelerationFactor, 10.0 / std::sqrt(3.0), 1e-15);
}

TEST(MinimumJerk, DerivativesMatchTheirIntegrals) {
    // Velocity and acceleration are the derivatives of position: central differences agree to
    // the difference's truncation error, O(h^2).
    const double distance_rad = 2.0;
    const double duration_s = 3.0;
    const double h = 1e-5;
    for (double t_s : {0.3, 0.9, 1.5, 2.2, 2.9}) {
        const ScalarMotion m = minimum_jerk_move(distance_rad, duration_s, t_s);
        const ScalarMotion before = minimum_jerk_move(distance_rad, duration_s, t_s - h);
        const ScalarMotion after = minimum_jerk_move(distance_rad, duration_s, t_s + h);
        EXPECT_NEAR(m.velocity, (after.position - before.position) / (2 * h), 1e-8);
        EXPECT_NEAR(m.acceleration, (after.velocity - before.velocity) / (2 * h), 1e-8);
    }
}

}  // namespace
}  // namespace estbench
