// Dense scans of a trajectory find its extremes.
#include "trajectory/joint_segment_trajectory.hpp"
#include "trajectory/oscillation_trajectory.hpp"
#include "trajectory/trajectory_error.hpp"
#include "trajectory/trajectory_scan.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

TEST(TrajectoryScan, FindsTheMinimumJerkPeakAtTheMidpoint) {
    // 1 rad in 2 s: the midpoint t = 1 s is a sample at 100 Hz, so the peak is exact.
    const JointSegmentTrajectory move({0.0}, {{{1.0}, 2.0}});
    const auto extremes = scan_trajectory(move, 100.0);
    ASSERT_EQ(extremes.size(), 1u);
    EXPECT_DOUBLE_EQ(extremes[0].peak_speed_rad_s, 15.0 / 8.0 / 2.0);
    EXPECT_DOUBLE_EQ(extremes[0].peak_speed_time_s, 1.0);
    EXPECT_EQ(extremes[0].min_q_rad, 0.0);
    EXPECT_DOUBLE_EQ(extremes[0].max_q_rad, 1.0);
    EXPECT_NEAR(extremes[0].peak_acceleration_rad_s2, 10.0 / std::sqrt(3.0) / 4.0, 1e-3);
}

TEST(TrajectoryScan, FindsASinusoidsAmplitudeAndPeakSpeed) {
    // Quarter-period samples hit the sinusoid's crests exactly: 0.5 Hz, sampled at 8 Hz.
    const OscillationTrajectory sine({{0.1, 0.3, constant_phase_law(0.5, 0.0)}}, 10.0, 0.0, 0.0);
    const auto extremes = scan_trajectory(sine, 8.0);
    EXPECT_NEAR(extremes[0].max_q_rad, 0.4, 1e-15);
    EXPECT_NEAR(extremes[0].min_q_rad, -0.2, 1e-15);
    EXPECT_NEAR(extremes[0].peak_speed_rad_s, 0.3 * 3.141592653589793, 1e-15);
}

TEST(TrajectoryScan, RefusesANonPositiveRate) {
    const JointSegmentTrajectory move({0.0}, {{{1.0}, 2.0}});
    EXPECT_THROW(scan_trajectory(move, 0.0), TrajectoryError);
}

TEST(TrajectoryScan, RefusesMoreThanABillionSamples) {
    // 2 s at 1e93 Hz (a fuzzed scenario's scan rate) does not fit a sample counter at all.
    const JointSegmentTrajectory move({0.0}, {{{1.0}, 2.0}});
    try {
        scan_trajectory(move, 1e93);
        ADD_FAILURE() << "no error";
    } catch (const TrajectoryError& e) {
        EXPECT_STREQ(e.what(), "trajectory scan: 2 s at 1e+93 Hz is more than 1e9 samples");
    }
    EXPECT_THROW(scan_trajectory(move, 5.1e8), TrajectoryError);  // 1.02e9 samples
}

}  // namespace
}  // namespace estbench
