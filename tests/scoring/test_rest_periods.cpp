// The still-period metric: rest intervals of a truth with known stops, and the RMSE and
// largest false motion of estimates with known errors there.
#include "scoring/rest_periods.hpp"
#include "scoring/scores.hpp"
#include "scoring/scoring_truth.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

// One joint at 1 kHz over [0, 3] s: at rest on [0, 1], moving at 0.5 rad/s on (1, 2), at rest
// again on [2, 2.1] (shorter than the 0.2 s minimum), then moving.
KinematicSeries stop_and_go_truth() {
    KinematicSeries truth;
    truth.joint_names = {"q1"};
    truth.position_rad.joint_count = truth.velocity_rad_s.joint_count = truth.acceleration_rad_s2.joint_count = 1;
    double q = 0.0;
    for (int i = 0; i <= 3000; ++i) {
        const double t = i / 1000.0;
        const bool resting = i <= 1000 || (i >= 2000 && i <= 2100);
        const double v = resting ? 0.0 : 0.5;
        truth.time_s.push_back(t);
        truth.position_rad.data.push_back(q);
        truth.velocity_rad_s.data.push_back(v);
        truth.acceleration_rad_s2.data.push_back(0.0);
        q += v / 1000.0;
    }
    return truth;
}

TEST(RestPeriods, OnlyStopsAsLongAsTheMinimumCount) {
    const std::vector<RestInterval> intervals = rest_intervals(stop_and_go_truth(), 0, RestSettings{});
    ASSERT_EQ(intervals.size(), 1u);
    EXPECT_DOUBLE_EQ(intervals[0].begin_s, 0.0);
    EXPECT_DOUBLE_EQ(intervals[0].end_s, 1.0);
    RestSettings shorter;
    shorter.min_duration_s = 0.1;
    EXPECT_EQ(rest_intervals(stop_and_go_truth(), 0, shorter).size(), 2u);
}

TEST(RestPeriods, APreparedTruthKeepsItsIntervalsAndFindsOthersAfresh) {
    const KinematicSeries truth = stop_and_go_truth();
    const ScoringTruth prepared(truth);  // default settings: the one long stop
    const std::vector<RestInterval> kept = prepared.rest_intervals(0, RestSettings{});
    ASSERT_EQ(kept.size(), 1u);
    EXPECT_EQ(kept[0].end_s, 1.0);
    RestSettings shorter;
    shorter.min_duration_s = 0.1;
    const std::vector<RestInterval> other = prepared.rest_intervals(0, shorter);
    ASSERT_EQ(other.size(), 2u);
    EXPECT_EQ(other[1].begin_s, 2.0);
    EXPECT_EQ(other[1].end_s, 2.1);
}

TEST(RestPeriods, RmseAndLargestFalseMotionOverTheEstimatesAtRest) {
    StillPeriodScore score({{0.0, 1.0}, {2.0, 2.5}});
    score.add(0.5, 0.03, 0.0);    // at rest: error 0.03
    score.add(0.9, -0.04, 0.0);   // at rest: error -0.04, the largest |v|
    score.add(1.5, 9.0, 0.5);     // moving: not counted
    score.add(2.2, 0.0, 0.0);     // at rest, exact
    EXPECT_EQ(score.count(), 3u);
    EXPECT_NEAR(score.velocity_rmse(), std::sqrt((0.03 * 0.03 + 0.04 * 0.04) / 3.0), 1e-15);
    EXPECT_DOUBLE_EQ(score.largest_false_motion(), 0.04);
}

TEST(RestPeriods, ARunWithoutRestReportsNaNNotZero) {
    StillPeriodScore score({});
    score.add(0.5, 0.1, 0.1);
    EXPECT_TRUE(std::isnan(score.velocity_rmse()));
    EXPECT_TRUE(std::isnan(score.largest_false_motion()));
}

// Through score_estimates: estimates = truth + 0.01 rad/s everywhere, +0.02 at t = 0.3 s.
TEST(RestPeriods, ScoreEstimatesReportsTheStillPeriodColumns) {
    const KinematicSeries truth = stop_and_go_truth();
    KinematicSeries estimates;
    estimates.velocity_rad_s.joint_count = 1;
    for (int i = 0; i <= 300; ++i) {
        const double t = i / 100.0;
        estimates.time_s.push_back(t);
        const double v = (t > 1.0 && t < 2.0) || t > 2.1 ? 0.5 : 0.0;
        estimates.velocity_rad_s.data.push_back(v + (i == 30 ? 0.02 : 0.01));
    }
    const std::vector<JointScore> scores = score_estimates(truth, estimates, ScoringOptions{});
    ASSERT_EQ(scores.size(), 1u);
    // 101 estimates at rest (t = 0.00 ... 1.00), one of them 0.02 off.
    EXPECT_NEAR(scores[0].vel_rest_rmse, std::sqrt((100 * 1e-4 + 4e-4) / 101.0), 1e-12);
    EXPECT_NEAR(scores[0].vel_rest_max_abs, 0.02, 1e-15);
}

}  // namespace
}  // namespace estbench
