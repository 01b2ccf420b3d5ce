// leaderboard.csv: the schema's columns first, in order; unranked rows have an empty rank.
#include "report/leaderboard_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

TEST(LeaderboardCsv, HeaderStartsWithTheSchemaColumns) {
    const std::string required =
        "scenario,rate_hz,sensor,causal,rank,estimator,params,runs,failed,vel_rmse_mean,"
        "vel_rmse_ci95,acc_rmse_mean,acc_rmse_ci95,vel_nrmse_mean,acc_nrmse_mean,"
        "vel_delay_s_mean,acc_delay_s_mean,vel_jitter_mean,acc_jitter_mean,"
        "vel_within_3sigma_mean,acc_within_3sigma_mean,ns_per_sample_median";
    const std::string header = leaderboard_csv_header();
    EXPECT_EQ(header.substr(0, required.size()), required);
    EXPECT_EQ(header.substr(required.size()),
              ",vel_nrmse_ci95,acc_nrmse_ci95,vel_delay_s_ci95,acc_delay_s_ci95,vel_jitter_ci95,"
              "acc_jitter_ci95,vel_max_abs_mean,acc_max_abs_mean,vel_nees_mean,acc_nees_mean,"
              "ns_p99_median,ns_max_max,samples,vel_rest_rmse_mean,vel_rest_rmse_ci95,"
              "vel_rest_max_abs_mean,vel_rest_max_abs_max,rest_samples");
}

TEST(LeaderboardCsv, Rows) {
    LeaderboardEntry entry;
    entry.scenario = "toy";
    entry.rate_hz = 50;
    entry.sensor = "paper";
    entry.causal = false;
    entry.rank = 0;
    entry.estimator = "smoother";
    entry.params = "w=3;order=2";
    entry.runs = 10;
    entry.failed = 10;
    entry.metrics.assign(metric_columns().size(), MeanWithInterval{NAN, NAN, 0});
    entry.ns_per_sample_median = NAN;
    entry.ns_p99_median = NAN;
    entry.ns_max_max = NAN;
    LeaderboardEntry scored = entry;
    scored.causal = true;
    scored.rank = 1;
    scored.failed = 0;
    scored.metrics[0] = {0.25, 0.125, 60};
    scored.ns_per_sample_median = 7;
    const std::string text = leaderboard_csv_text({scored, entry});
    // 40 columns: 9 identifying, 12 statistics, ns median, 10 statistics, 2 timing, samples,
    // then the still-period columns (3 statistics, the largest false motion, rest samples).
    const std::size_t first = text.find('\n') + 1;
    const std::size_t second = text.find('\n', first) + 1;
    EXPECT_EQ(text.substr(first, second - first),
              "toy,50,paper,true,1,smoother,w=3;order=2,10,0,0.25,0.125,,,,,,,,,,,7,,,,,,,,,,,,,60,,,,,0\n");
    EXPECT_EQ(text.substr(second), "toy,50,paper,false,,smoother,w=3;order=2,10,10,,,,,,,,,,,,,,,,,,,,,,,,,,0,,,,,0\n");
}

}  // namespace
}  // namespace estbench
