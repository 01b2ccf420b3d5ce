// A matrix run as three shards and merged with `estbench leaderboard` equals the whole run:
// identical metric columns in runs.csv and leaderboard.csv, the same kept estimates. A merge
// that lacks a shard says so and exits with status 3.
#include "cli_run.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

using namespace testing;

TEST(ShardMerge, MergedShardsEqualTheWholeRun) {
    ScratchDir dir;
    const std::string matrix = shell_quoted(kFixtures / "tiny_matrix.yaml");
    const std::string cache = " --cache-dir " + shell_quoted(dir / "cache");
    const CliResult whole = run_cli("run " + matrix + " -o " + shell_quoted(dir / "whole") + cache);
    ASSERT_EQ(whole.exit_status, 0) << whole.output;
    std::size_t shard_rows = 0;
    for (int i = 1; i <= 3; ++i) {
        const auto out = dir / ("shard" + std::to_string(i));
        const CliResult shard = run_cli("run " + matrix + " -o " + shell_quoted(out) + " --shard " +
                                        std::to_string(i) + "/3" + cache);
        ASSERT_EQ(shard.exit_status, 0) << shard.output;
        shard_rows += rows_without_timing(out / "runs.csv").size() - 1;
    }
    EXPECT_EQ(shard_rows, 32u * 6u);  // the shards partition the runs

    const CliResult merge = run_cli("leaderboard " + shell_quoted(dir / "shard1") + " " + shell_quoted(dir / "shard2") +
                                    " " + shell_quoted(dir / "shard3") + " -o " + shell_quoted(dir / "merged"));
    ASSERT_EQ(merge.exit_status, 0) << merge.output;
    EXPECT_EQ(rows_without_timing(dir / "merged" / "runs.csv"), rows_without_timing(dir / "whole" / "runs.csv"));
    EXPECT_EQ(rows_without_timing(dir / "merged" / "leaderboard.csv"),
              rows_without_timing(dir / "whole" / "leaderboard.csv"));
    EXPECT_EQ(read_text(dir / "merged" / "estimates" / "index.csv"),
              read_text(dir / "whole" / "estimates" / "index.csv"));
    EXPECT_EQ(read_text(dir / "merged" / "truth" / "short_toy.csv"),
              read_text(dir / "whole" / "truth" / "short_toy.csv"));
    EXPECT_NE(read_text(dir / "merged" / "provenance.json").find("\"merged_from\""), std::string::npos);

    // Re-aggregating the merged folder changes nothing.
    const CliResult again = run_cli("leaderboard " + shell_quoted(dir / "merged"));
    ASSERT_EQ(again.exit_status, 0) << again.output;
    EXPECT_EQ(rows_without_timing(dir / "merged" / "leaderboard.csv"),
              rows_without_timing(dir / "whole" / "leaderboard.csv"));

    const CliResult partial = run_cli("leaderboard " + shell_quoted(dir / "shard1") + " " + shell_quoted(dir / "shard3") +
                                      " -o " + shell_quoted(dir / "partial"));
    EXPECT_EQ(partial.exit_status, 3) << partial.output;
    EXPECT_NE(partial.output.find("shards 1/3, 3/3 only"), std::string::npos) << partial.output;
    EXPECT_TRUE(std::filesystem::exists(dir / "partial" / "leaderboard.csv"));

    // A shard given twice, as the same folder or as a copy, is named and nothing is merged.
    const CliResult twice = run_cli("leaderboard " + shell_quoted(dir / "shard1") + " " + shell_quoted(dir / "shard1") +
                                    " " + shell_quoted(dir / "shard2") + " -o " + shell_quoted(dir / "twice"));
    EXPECT_EQ(twice.exit_status, 1) << twice.output;
    EXPECT_NE(twice.output.find("shard1 is given twice"), std::string::npos) << twice.output;
    std::filesystem::copy(dir / "shard2", dir / "shard2_copy", std::filesystem::copy_options::recursive);
    std::filesystem::remove(dir / "shard2_copy" / ".lock");
    const CliResult duplicate = run_cli("leaderboard " + shell_quoted(dir / "shard1") + " " + shell_quoted(dir / "shard2") +
                                        " " + shell_quoted(dir / "shard2_copy") + " " + shell_quoted(dir / "shard3") +
                                        " -o " + shell_quoted(dir / "duplicate"));
    EXPECT_EQ(duplicate.exit_status, 1) << duplicate.output;
    EXPECT_NE(duplicate.output.find("duplicate shard: " + (dir / "shard2").string() + " and " +
                                    (dir / "shard2_copy").string() + " both hold shard 2/3"),
              std::string::npos) << duplicate.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "duplicate" / "runs.csv"));
}

}  // namespace
}  // namespace estbench
