// Pieces played one after another, each on its own clock.
#include "trajectory/chained_trajectory.hpp"
#include "trajectory/joint_segment_trajectory.hpp"
#include "trajectory/trajectory_error.hpp"

#include <gtest/gtest.h>

#include <memory>

namespace estbench {
namespace {

TEST(ChainedTrajectory, PlaysPiecesInTurn) {
    auto first = std::make_shared<JointSegmentTrajectory>(std::vector<double>{0.0}, std::vector<JointSegment>{{{1.0}, 2.0}});
    auto second = std::make_shared<JointSegmentTrajectory>(std::vector<double>{1.0}, std::vector<JointSegment>{{{3.0}, 1.0}});
    const ChainedTrajectory chain({first, second});
    EXPECT_DOUBLE_EQ(chain.duration_s(), 3.0);
    double q, qd, qdd;
    chain.evaluate(1.0, &q, &qd, &qdd);
    EXPECT_NEAR(q, 0.5, 1e-15);  // the middle of the first minimum-jerk move
    chain.evaluate(2.5, &q, &qd, &qdd);
    EXPECT_NEAR(q, 2.0, 1e-15);  // the middle of the second
    chain.evaluate(10.0, &q, &qd, &qdd);
    EXPECT_DOUBLE_EQ(q, 3.0);
    EXPECT_DOUBLE_EQ(qd, 0.0);
}

TEST(ChainedTrajectory, RefusesMismatchedPieces) {
    auto one = std::make_shared<JointSegmentTrajectory>(std::vector<double>{0.0}, std::vector<JointSegment>{});
    auto two = std::make_shared<JointSegmentTrajectory>(std::vector<double>{0.0, 0.0}, std::vector<JointSegment>{});
    EXPECT_THROW(ChainedTrajectory({one, two}), TrajectoryError);
    EXPECT_THROW(ChainedTrajectory({}), TrajectoryError);
}

}  // namespace
}  // namespace estbench
