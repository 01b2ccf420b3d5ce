// Segment durations from the speed limits, and the speed-limit check.
#include "trajectory/segment_timing.hpp"
#include "trajectory/trajectory_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

TEST(SegmentTiming, ShortestDurationPutsTheSlowestJointAtItsFraction) {
    SegmentTimingPolicy policy;
    policy.speed_limit_fraction = 0.75;
    policy.rounding_s = 1e-6;
    // Joint 1: 1.5 rad at 0.75 * 0.5 rad/s -> 15/8 * 1.5 / 0.375 = 7.5 s; joint 2: 3 s.
    const double duration_s =
        shortest_segment_duration_s({0.0, 0.0}, {1.5, -1.2}, {0.5, 1.0}, policy);
    EXPECT_NEAR(duration_s, 7.5, 1e-6);
}

TEST(SegmentTiming, RoundsUpToItsGrid) {
    SegmentTimingPolicy policy;
    policy.speed_limit_fraction = 1.0;
    policy.rounding_s = 0.01;
    // 15/8 * 1 / 0.6 = 3.125 s -> 3.13 s.
    EXPECT_NEAR(shortest_segment_duration_s({0.0}, {1.0}, {0.6}, policy), 3.13, 1e-12);
    // No motion still takes one grid step.
    EXPECT_NEAR(shortest_segment_duration_s({0.2}, {0.2}, {0.6}, policy), 0.01, 1e-15);
}

TEST(SegmentTiming, AccelerationBoundLengthensShortMoves) {
    SegmentTimingPolicy policy;
    policy.speed_limit_fraction = 1.0;
    policy.rounding_s = 1e-9;
    policy.acceleration_limit_rad_s2 = 2.0;
    // 0.01 rad: speed alone gives 0.03125 s; acceleration 10/sqrt(3) * 0.01 / T^2 <= 2 gives
    // T = sqrt(0.028867513 ...) = 0.169904 s.
    const double expected_s = std::sqrt(10.0 / std::sqrt(3.0) * 0.01 / 2.0);
    EXPECT_NEAR(shortest_segment_duration_s({0.0}, {0.01}, {0.6}, policy), expected_s, 1e-8);
}

TEST(SegmentTiming, ComputedDurationsNeverViolate) {
    SegmentTimingPolicy policy;
    policy.speed_limit_fraction = 1.0;
    const std::vector<double> from{0.1, 2.0, -1.0}, to{1.7, -0.4, 0.0}, limits{0.628, 0.628, 0.838};
    const double duration_s = shortest_segment_duration_s(from, to, limits, policy);
    EXPECT_FALSE(find_speed_limit_violation(from, to, duration_s, limits).has_value());
}

TEST(SegmentTiming, NamesTheJointThatIsTooFast) {
    // Joint 2 (index 1) moves 1 rad in 2 s: peak 0.9375 rad/s > 0.838.
    const auto violation =
        find_speed_limit_violation({0.0, 0.0, 0.0}, {0.5, 1.0, 0.2}, 2.0, {0.628, 0.838, 0.838});
    ASSERT_TRUE(violation.has_value());
    EXPECT_EQ(violation->joint, 1u);
    EXPECT_DOUBLE_EQ(violation->peak_speed_rad_s, 0.9375);
    EXPECT_DOUBLE_EQ(violation->limit_rad_s, 0.838);
    EXPECT_DOUBLE_EQ(violation->shortest_duration_s, 15.0 / 8.0 / 0.838);
}

TEST(SegmentTiming, ExactlyAtTheLimitIsAllowed) {
    // 15/8 * 0.5 / 1.5 = 0.625 rad/s exactly, limit 0.625.
    EXPECT_FALSE(find_speed_limit_violation({0.0}, {0.5}, 1.5, {0.625}).has_value());
}

TEST(SegmentTiming, RefusesMismatchedSizesAndBadPolicies) {
    SegmentTimingPolicy policy;
    EXPECT_THROW(shortest_segment_duration_s({0.0}, {1.0, 2.0}, {1.0}, policy), TrajectoryError);
    EXPECT_THROW(shortest_segment_duration_s({0.0}, {1.0}, {0.0}, policy), TrajectoryError);
    policy.speed_limit_fraction = 1.5;
    EXPECT_THROW(shortest_segment_duration_s({0.0}, {1.0}, {1.0}, policy), TrajectoryError);
}

}  // namespace
}  // namespace estbench
