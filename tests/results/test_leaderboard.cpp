// The leaderboard on hand-made rows: means and intervals over seeds x joints, failures
// counted and left out of the means, causal and non-causal ranked apart, groups in plan order.
#include "results/leaderboard.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

PlannedRun planned(std::size_t index, const std::string& estimator, bool causal,
                   const std::string& scenario, double rate, std::uint64_t seed) {
    PlannedRun run;
    run.index = index;
    run.estimator = estimator;
    run.causal = causal;
    run.scenario = scenario;
    run.rate_hz = rate;
    run.sensor = "paper";
    run.seed = seed;
    run.joint_count = 2;
    return run;
}

// Two joints; vel_rmse = base + joint/10 + seed/100, ns_per_sample = 10 * joint.
std::vector<RunRow> rows_of(const PlannedRun& run, double base, RunStatus status = RunStatus::ok) {
    std::vector<RunRow> rows;
    for (std::size_t j = 1; j <= 2; ++j) {
        RunRow row;
        row.estimator = run.estimator;
        row.scenario = run.scenario;
        row.rate_hz = run.rate_hz;
        row.sensor = run.sensor;
        row.seed = run.seed;
        row.joint = j;
        row.status = status;
        if (status == RunStatus::ok) {
            row.score.vel_rmse = base + 0.1 * double(j) + 0.01 * double(run.seed);
            row.score.acc_rmse = 10 * base;
            row.ns_per_sample = 10.0 * double(j);
            row.ns_max = 100.0 * double(run.seed);
        }
        rows.push_back(row);
    }
    return rows;
}

class LeaderboardTest : public ::testing::Test {
protected:
    void SetUp() override {
        // Group toy@50: estimators b (causal, best), a (causal), smoother (non-causal, best of
        // all), broken (causal, always fails); seeds 1 and 2. Then group toy@100 with a only.
        const struct {
            const char* name;
            bool causal;
            double base;
        } configs[] = {{"a", true, 2.0}, {"b", true, 1.0}, {"smoother", false, 0.5}, {"broken", true, 0}};
        std::size_t index = 0;
        for (std::uint64_t seed : {1, 2})
            for (const auto& c : configs) {
                plan.push_back(planned(index++, c.name, c.causal, "toy", 50, seed));
                const bool broken = std::string(c.name) == "broken";
                auto r = rows_of(plan.back(), c.base, broken ? RunStatus::crashed : RunStatus::ok);
                rows.insert(rows.end(), r.begin(), r.end());
            }
        plan.push_back(planned(index++, "a", true, "toy", 100, 1));
        auto r = rows_of(plan.back(), 3.0);
        rows.insert(rows.end(), r.begin(), r.end());
        plan.push_back(planned(index++, "a", true, "toy", 100, 2));  // planned, no result
    }
    std::vector<PlannedRun> plan;
    std::vector<RunRow> rows;
};

TEST_F(LeaderboardTest, RanksCausalAndNonCausalApart) {
    const auto board = compute_leaderboard(plan, rows);
    ASSERT_EQ(board.size(), 5u);
    EXPECT_EQ(board[0].estimator, "b");
    EXPECT_EQ(board[0].rank, 1u);
    EXPECT_EQ(board[1].estimator, "a");
    EXPECT_EQ(board[1].rank, 2u);
    EXPECT_EQ(board[2].estimator, "broken");  // causal, but nothing scored: unranked, last
    EXPECT_EQ(board[2].rank, 0u);
    EXPECT_EQ(board[3].estimator, "smoother");
    EXPECT_FALSE(board[3].causal);
    EXPECT_EQ(board[3].rank, 1u);  // first among the non-causal, though best overall
    EXPECT_EQ(board[4].rate_hz, 100.0);
    EXPECT_EQ(board[4].rank, 1u);
}

TEST_F(LeaderboardTest, MeansAndIntervalsOverSeedsAndJoints) {
    const auto board = compute_leaderboard(plan, rows);
    const LeaderboardEntry& b = board[0];
    EXPECT_EQ(b.runs, 2u);
    EXPECT_EQ(b.failed, 0u);
    // vel_rmse of b: 1 + {0.1, 0.2} + {0.01, 0.02} -> 1.11, 1.21, 1.12, 1.22.
    const MeanWithInterval& vel = b.metrics[0];
    EXPECT_EQ(vel.count, 4u);
    EXPECT_NEAR(vel.mean, 1.165, 1e-12);
    const double s = std::sqrt((0.055 * 0.055 + 0.045 * 0.045 + 0.045 * 0.045 + 0.055 * 0.055) / 3.0);
    EXPECT_NEAR(vel.ci95, 3.1824463053 * s / 2.0, 1e-9);  // t(0.975, 3) = 3.1824463
    EXPECT_NEAR(b.metrics[1].mean, 10.0, 1e-12);           // acc_rmse
    EXPECT_TRUE(std::isnan(b.metrics[2].mean));            // vel_nrmse: not in these rows
    EXPECT_DOUBLE_EQ(b.ns_per_sample_median, 15.0);        // median of 10, 20, 10, 20
    EXPECT_DOUBLE_EQ(b.ns_max_max, 200.0);
}

TEST_F(LeaderboardTest, FailedRunsAreCountedNotAveraged) {
    const auto board = compute_leaderboard(plan, rows);
    EXPECT_EQ(board[2].runs, 2u);
    EXPECT_EQ(board[2].failed, 2u);
    EXPECT_EQ(board[2].metrics[0].count, 0u);
    EXPECT_EQ(board[4].runs, 1u);  // the second seed of toy@100 has no result yet
}

TEST_F(LeaderboardTest, RowOrderDoesNotMatter) {
    std::vector<RunRow> reversed(rows.rbegin(), rows.rend());
    const auto a = compute_leaderboard(plan, rows);
    const auto b = compute_leaderboard(plan, reversed);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].estimator, b[i].estimator);
        const double x = a[i].metrics[0].mean, y = b[i].metrics[0].mean;
        EXPECT_TRUE(x == y || (std::isnan(x) && std::isnan(y))) << i;  // bit-identical
        EXPECT_EQ(a[i].metrics[0].count, b[i].metrics[0].count);
    }
}

}  // namespace
}  // namespace estbench
