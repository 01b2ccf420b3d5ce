// Reading back plan.csv and run result files: exact round trip of what the report layer
// writes, and errors that name the file, line and column.
#include "report/atomic_file.hpp"
#include "report/plan_csv.hpp"
#include "report/runs_csv.hpp"
#include "results/run_folder.hpp"
#include "results/run_folder_reader.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <unistd.h>

namespace estbench {
namespace {

namespace fs = std::filesystem;

using testing::ScratchDir;

TEST(RunFolderReader, PlanRoundTrips) {
    ScratchDir dir;
    std::vector<PlannedRun> plan(2);
    plan[0] = {0, "0123456789abcdef", 0, "kalman", "1.0.0", "q=0.01;continuous=0", true,
               "toy", 50, "paper", 1, 6, true};
    plan[1] = {1, "fedcba9876543210", 0, "smoother", "2.1", "w=3", false, "toy", 1e4, "enc, v2", 7, 6, false};
    const fs::path file = dir / "plan.csv";
    write_plan_csv(file, plan);
    const auto back = read_plan(file);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[1].run_id, "fedcba9876543210");
    EXPECT_EQ(back[1].sensor, "enc, v2");
    EXPECT_FALSE(back[1].causal);
    EXPECT_EQ(back[1].rate_hz, 1e4);
    EXPECT_EQ(back[0].params, "q=0.01;continuous=0");
    EXPECT_TRUE(back[0].keep_estimates);
    EXPECT_EQ(back[0].joint_count, 6u);
}

TEST(RunFolderReader, RunRowsRoundTripExactly) {
    ScratchDir dir;
    RunRow row;
    row.estimator = "kalman";
    row.params = "q=0.01";
    row.scenario = "toy";
    row.rate_hz = 50;
    row.sensor = "paper";
    row.seed = 3;
    row.joint = 2;
    row.status = RunStatus::error;
    row.message = "plugin 'x' said \"no\", at t = 0.5 s\nthen stopped";
    row.score.vel_rmse = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
    row.score.acc_delay_s = -1.0 / 3.0;
    row.ns_max = 1234.5;
    const fs::path file = dir / "rows.csv";
    write_runs_csv(file, {row});
    const auto back = read_run_rows(file);
    ASSERT_EQ(back.size(), 1u);
    EXPECT_EQ(back[0].message, "plugin 'x' said \"no\", at t = 0.5 s then stopped");
    EXPECT_EQ(back[0].status, RunStatus::error);
    EXPECT_EQ(back[0].score.vel_rmse, 0.1 + 0.2);
    EXPECT_EQ(back[0].score.acc_delay_s, -1.0 / 3.0);
    EXPECT_EQ(back[0].ns_max, 1234.5);
    EXPECT_TRUE(std::isnan(back[0].score.vel_within_3sigma));
    EXPECT_EQ(back[0].seed, 3u);
    EXPECT_EQ(back[0].joint, 2u);
}

TEST(RunFolderReader, MalformedFilesNameFileLineAndColumn) {
    ScratchDir dir;
    const fs::path file = dir / "bad_rows.csv";
    std::ofstream(file) << runs_csv_header() << "\n"
                        << "kalman,,toy,50,paper,1,1,sleeping,,1,2,3,4,5,6,7,8,9,10,,,1,2,3,,,,\n";
    try {
        read_run_rows(file);
        FAIL();
    } catch (const RunFolderError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("bad_rows.csv"), std::string::npos) << what;
        EXPECT_NE(what.find("2"), std::string::npos) << what;
        EXPECT_NE(what.find("sleeping"), std::string::npos) << what;
    }
    std::ofstream(file) << "estimator,params\nkalman,\n";
    EXPECT_THROW(read_run_rows(file), RunFolderError);
}

TEST(RunFolderReader, ResultOfAnotherRunIsRefused) {
    ScratchDir scratch;
    const fs::path dir = scratch.path();
    fs::create_directories(dir / "runs");
    PlannedRun run{0, "00000000000000aa", 0, "kalman", "1", "q=1", true, "toy", 50, "paper", 1, 1, false};
    EXPECT_FALSE(read_run_result(dir, run).has_value());
    RunRow row;
    row.estimator = "kalman";
    row.params = "q=2";  // not this run's parameters
    row.scenario = "toy";
    row.rate_hz = 50;
    row.sensor = "paper";
    row.seed = 1;
    write_file_atomically(run_folder::run_result_file(dir, run.run_id), run_result_text({row}));
    EXPECT_THROW(read_run_result(dir, run), RunFolderError);
    row.params = "q=1";
    write_file_atomically(run_folder::run_result_file(dir, run.run_id), run_result_text({row}));
    EXPECT_EQ(read_run_result(dir, run)->size(), 1u);
    // Without its end record (an old or cut file) the result is refused.
    write_runs_csv(run_folder::run_result_file(dir, run.run_id), {row});
    EXPECT_THROW(read_run_result(dir, run), RunFolderError);
}

}  // namespace
}  // namespace estbench
