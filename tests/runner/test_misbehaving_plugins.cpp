// A matrix with plugins that crash (SIGSEGV, SIGABRT), hang, throw or return NaN: the run
// completes, each gets its status and message, and the good plugins' results
// are exactly those of a matrix without the bad ones.
#include "cli_run.hpp"
#include "results/run_folder_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace estbench {
namespace {

using namespace testing;

TEST(MisbehavingPlugins, EveryFailureIsAStatusAndEveryGoodResultIsThere) {
    ScratchDir dir;
    const auto out = dir / "run";
    const CliResult run = run_cli("run " + shell_quoted(kFixtures / "misbehaving_matrix.yaml") + " -o " +
                                  shell_quoted(out) + " --plugin-dir " + shell_quoted(ESTBENCH_TEST_PLUGIN_DIR));
    ASSERT_EQ(run.exit_status, 2) << run.output;  // finished, some runs failed

    const std::vector<RunRow> rows = read_run_rows(out / "runs.csv");
    ASSERT_EQ(rows.size(), 7u * 2u * 6u);  // 7 configurations x 2 seeds x 6 joints
    std::map<std::string, std::vector<const RunRow*>> by_config;
    for (const RunRow& row : rows) by_config[row.estimator + " " + row.params].push_back(&row);
    auto expect_all = [&](const std::string& config, RunStatus status, const std::string& words) {
        ASSERT_EQ(by_config[config].size(), 12u) << config;
        for (const RunRow* row : by_config[config]) {
            EXPECT_EQ(row->status, status) << config;
            EXPECT_NE(row->message.find(words), std::string::npos) << config << ": " << row->message;
            EXPECT_TRUE(std::isnan(row->score.vel_rmse)) << config;
        }
    };
    expect_all("crashes abort=0", RunStatus::crashed, "killed by signal 11");
    expect_all("crashes abort=1", RunStatus::crashed, "killed by signal 6");
    expect_all("hangs ", RunStatus::timeout, "limits.timeout_s = 1.5 s");
    expect_all("update_throws ", RunStatus::error, "deliberate failure on the third sample");
    expect_all("nan_output ", RunStatus::invalid_output, "velocity of joint 1 is nan");
    for (const char* good : {"finite_difference ", "kalman "}) {
        bool found = false;
        for (const auto& [config, config_rows] : by_config) {
            if (config.rfind(good, 0) != 0) continue;
            found = true;
            for (const RunRow* row : config_rows) {
                EXPECT_EQ(row->status, RunStatus::ok) << config;
                EXPECT_TRUE(std::isfinite(row->score.vel_rmse)) << config;
                EXPECT_TRUE(std::isfinite(row->ns_per_sample)) << config;
            }
        }
        EXPECT_TRUE(found) << good;
    }

    // The same good configurations in a matrix of their own give the same metric columns.
    const std::string clean_matrix =
        "name: clean\nscenarios: [" + (kFixtures / "short_toy.yaml").string() +
        "]\nrates_hz: [50]\ntruth_rate_hz: 1000\nsensors:\n  uniform:\n"
        "    noise: {kind: uniform, bound_rad: 0.01}\nseeds: [1, 2]\n"
        "estimators:\n  - plugin: finite_difference\n  - plugin: kalman\nkeep: none\n";
    const auto clean_out = dir / "clean";
    const CliResult clean = run_cli("run " + shell_quoted(dir.write("clean.yaml", clean_matrix)) + " -o " +
                                    shell_quoted(clean_out) + " --cache-dir " + shell_quoted(out / "cache"));
    ASSERT_EQ(clean.exit_status, 0) << clean.output;
    auto good_rows = rows_without_timing(out / "runs.csv");
    std::erase_if(good_rows, [](const std::vector<std::string>& r) {
        return r[0] != "estimator" && r[0] != "finite_difference" && r[0] != "kalman";
    });
    EXPECT_EQ(good_rows, rows_without_timing(clean_out / "runs.csv"));

    // The leaderboard ranks the good ones and counts the failures of the others.
    const auto board = rows_without_timing(out / "leaderboard.csv");
    const std::size_t estimator = column(board, "estimator"), rank = column(board, "rank"),
                      failed = column(board, "failed");
    for (std::size_t i = 1; i < board.size(); ++i) {
        const bool good = board[i][estimator] == "finite_difference" || board[i][estimator] == "kalman";
        EXPECT_EQ(board[i][failed], good ? "0" : "2") << board[i][estimator];
        EXPECT_EQ(board[i][rank].empty(), !good) << board[i][estimator];
    }
}

}  // namespace
}  // namespace estbench
