// runs.csv: the golden header of docs/running-a-matrix.md, "The run folder schema", and cells that stay one field.
#include "report/runs_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

TEST(RunsCsv, GoldenHeader) {
    EXPECT_EQ(runs_csv_header(),
              "estimator,params,scenario,rate_hz,sensor,seed,joint,status,message,vel_rmse,"
              "acc_rmse,vel_nrmse,acc_nrmse,vel_max_abs,acc_max_abs,vel_delay_s,acc_delay_s,"
              "vel_jitter,acc_jitter,vel_within_3sigma,acc_within_3sigma,ns_per_sample,ns_p99,"
              "ns_max,vel_nees,acc_nees,vel_rest_rmse,vel_rest_max_abs");
}

TEST(RunsCsv, OnlyTimingColumnsAreHostDependent) {
    std::string host_dependent;
    for (const MetricColumn& c : metric_columns())
        if (c.host_dependent) host_dependent += std::string(host_dependent.empty() ? "" : ",") + c.name;
    EXPECT_EQ(host_dependent, "ns_per_sample,ns_p99,ns_max");
}

TEST(RunsCsv, RowsWithEmptyCellsForMetricsThatDoNotApply) {
    RunRow ok;
    ok.estimator = "finite_difference";
    ok.scenario = "toy";
    ok.rate_hz = 50;
    ok.sensor = "paper";
    ok.seed = 1;
    ok.joint = 1;
    ok.score.vel_rmse = 0.5;
    ok.score.acc_rmse = 12;
    ok.ns_per_sample = 3.25;
    RunRow failed = ok;
    failed.joint = 2;
    failed.status = RunStatus::crashed;
    failed.message = "the worker process was killed by signal 11 (Segmentation fault), at once";
    failed.score = RunRow::not_applicable_score();
    failed.ns_per_sample = NAN;
    const std::string text = runs_csv_text({ok, failed});
    const std::string expected =
        runs_csv_header() + "\n" +
        "finite_difference,,toy,50,paper,1,1,ok,,0.5,12,,,,,,,,,,,3.25,,,,,,\n"
        "finite_difference,,toy,50,paper,1,2,crashed,\"the worker process was killed by signal 11 "
        "(Segmentation fault), at once\",,,,,,,,,,,,,,,,,,,\n";
    EXPECT_EQ(text, expected);
}

}  // namespace
}  // namespace estbench
