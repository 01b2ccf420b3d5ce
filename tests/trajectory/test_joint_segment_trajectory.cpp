// Piecewise minimum-jerk joint trajectories: waypoints reached at rest, dwells hold.
#include "trajectory/joint_segment_trajectory.hpp"
#include "trajectory/trajectory_error.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace estbench {
namespace {

struct Sample {
    std::vector<double> q, qd, qdd;
};

Sample at(const ReferenceTrajectory& trajectory, double t_s) {
    Sample s{std::vector<double>(trajectory.joint_count()), std::vector<double>(trajectory.joint_count()),
             std::vector<double>(trajectory.joint_count())};
    trajectory.evaluate(t_s, s.q.data(), s.qd.data(), s.qdd.data());
    return s;
}

JointSegmentTrajectory two_moves_and_a_dwell() {
    return JointSegmentTrajectory({0.0, 1.0},
                                  {{{1.0, 0.5}, 2.0}, {{1.0, 0.5}, 0.5}, {{-1.0, 0.5}, 4.0}});
}

TEST(JointSegmentTrajectory, DurationIsTheSumOfSegments) {
    const auto trajectory = two_moves_and_a_dwell();
    EXPECT_DOUBLE_EQ(trajectory.duration_s(), 6.5);
    EXPECT_DOUBLE_EQ(trajectory.segment_start_s(1), 2.0);
    EXPECT_DOUBLE_EQ(trajectory.segment_start_s(2), 2.5);
}

TEST(JointSegmentTrajectory, ReachesEachWaypointAtRest) {
    const auto trajectory = two_moves_and_a_dwell();
    for (double t_s : {0.0, 2.0, 2.5, 6.5}) {
        const Sample s = at(trajectory, t_s);
        for (std::size_t j = 0; j < 2; ++j) {
            EXPECT_NEAR(s.qd[j], 0.0, 1e-14) << "t=" << t_s << " joint " << j;
            EXPECT_NEAR(s.qdd[j], 0.0, 1e-13) << "t=" << t_s << " joint " << j;
        }
    }
    EXPECT_DOUBLE_EQ(at(trajectory, 0.0).q[0], 0.0);
    EXPECT_DOUBLE_EQ(at(trajectory, 2.0).q[0], 1.0);
    EXPECT_DOUBLE_EQ(at(trajectory, 6.5).q[0], -1.0);
    EXPECT_DOUBLE_EQ(at(trajectory, 2.0).q[1], 0.5);
}

TEST(JointSegmentTrajectory, DwellHoldsStill) {
    const auto trajectory = two_moves_and_a_dwell();
    const Sample s = at(trajectory, 2.25);
    EXPECT_DOUBLE_EQ(s.q[0], 1.0);
    EXPECT_DOUBLE_EQ(s.q[1], 0.5);
    EXPECT_EQ(s.qd[0], 0.0);
    EXPECT_EQ(s.qdd[1], 0.0);
}

TEST(JointSegmentTrajectory, JointsMoveInStep) {
    // Midway through the first segment each joint is halfway and at its peak speed.
    const auto trajectory = two_moves_and_a_dwell();
    const Sample s = at(trajectory, 1.0);
    EXPECT_DOUBLE_EQ(s.q[0], 0.5);
    EXPECT_DOUBLE_EQ(s.q[1], 0.75);
    EXPECT_DOUBLE_EQ(s.qd[0], 15.0 / 8.0 * 1.0 / 2.0);
    EXPECT_DOUBLE_EQ(s.qd[1], 15.0 / 8.0 * -0.5 / 2.0);
}

TEST(JointSegmentTrajectory, HoldsItsEndAfterwardsAndItsStartBefore) {
    const auto trajectory = two_moves_and_a_dwell();
    const Sample after = at(trajectory, 100.0);
    EXPECT_DOUBLE_EQ(after.q[0], -1.0);
    EXPECT_EQ(after.qd[0], 0.0);
    const Sample before = at(trajectory, -1.0);
    EXPECT_DOUBLE_EQ(before.q[1], 1.0);
    EXPECT_EQ(before.qd[1], 0.0);
}

TEST(JointSegmentTrajectory, RefusesBadSegments) {
    EXPECT_THROW(JointSegmentTrajectory({0.0, 0.0}, {{{1.0}, 1.0}}), TrajectoryError);
    EXPECT_THROW(JointSegmentTrajectory({0.0}, {{{1.0}, 0.0}}), TrajectoryError);
    EXPECT_THROW(JointSegmentTrajectory({}, {}), TrajectoryError);
}

}  // namespace
}  // namespace estbench
