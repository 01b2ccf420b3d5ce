// Golden headers: tuned_leaderboard.csv, robustness.csv and tuning/history.csv keep their
// columns (docs/tuning.md documents each; readers such as scripts/plot_results.py rely on them).
#include "report/tuned_leaderboard_csv.hpp"
#include "report/tuning_history_csv.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

TEST(TunedLeaderboardCsv, GoldenHeader) {
    EXPECT_EQ(tuned_leaderboard_csv_header(),
              "scenario,rate_hz,sensor,causal,protocol,rank,estimator,params,at_bound,objective,trained_on,"
              "training_seeds,held_out_seeds,search_space,tuning_metric,across_scenarios,training_value,"
              "evaluations,runs,failed,vel_rmse_mean,vel_rmse_ci95,acc_rmse_mean,acc_rmse_ci95,vel_nrmse_mean,vel_nrmse_ci95,"
              "acc_nrmse_mean,acc_nrmse_ci95,vel_delay_s_mean,vel_delay_s_ci95,acc_delay_s_mean,"
              "acc_delay_s_ci95,vel_jitter_mean,vel_jitter_ci95,acc_jitter_mean,acc_jitter_ci95,"
              "vel_within_3sigma_mean,acc_within_3sigma_mean,vel_max_abs_mean,acc_max_abs_mean,values,"
              "ns_per_sample_median,note");
}

TEST(RobustnessCsv, GoldenHeader) {
    EXPECT_EQ(robustness_csv_header(),
              "rate_hz,sensor,estimator,scenario,self_vel_rmse,loso_vel_rmse,all_vel_rmse,loso_loss,all_loss,"
              "lo_sensor_sources,lo_sensor_worst_vel_rmse,lo_sensor_median_loss,lo_sensor_worst_loss,"
              "lo_sensor_worst_source,lo_rate_sources,lo_rate_worst_vel_rmse,lo_rate_median_loss,"
              "lo_rate_worst_loss,lo_rate_worst_source");
}

TEST(TuningHistoryCsv, GoldenHeader) {
    EXPECT_EQ(tuning_history_csv_header(),
              "rate_hz,sensor,estimator,objective,phase,evaluation,params,objective_value,per_scenario,note");
}

TEST(TunedLeaderboardCsv, OneRowPerEntryWithEveryColumn) {
    TunedEntry e;
    e.scenario = "toy";
    e.rate_hz = 50;
    e.sensor = "uniform";
    e.protocol = "loso";
    e.rank = 2;
    e.estimator = "kalman";
    e.params = "q=0.5;r=0";
    e.at_bound = "q=high (the declared limit)";
    e.search_space = "q=log[1e-06,1000]";
    e.metrics.assign(17, MeanWithInterval{0.25, 0.01, 12});
    const std::string text = tuned_leaderboard_csv_text({e});
    const std::string row = text.substr(text.find('\n') + 1);
    std::size_t header_commas = 0, row_commas = 0;
    for (char c : tuned_leaderboard_csv_header()) header_commas += c == ',';
    for (char c : row) row_commas += c == ',';
    EXPECT_EQ(row_commas, header_commas + 1);  // + the quoted search space's comma
    EXPECT_EQ(row.rfind("toy,50,uniform,1,loso,2,kalman,q=0.5;r=0,q=high (the declared limit),", 0), 0u) << row;
}

}  // namespace
}  // namespace estbench
