// Two runs of the same matrix (each simulating its own truth) give the same metric columns,
// the same leaderboard apart from timing, and the same kept estimates and truth, byte for byte.
#include "cli_run.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

using namespace testing;

TEST(Determinism, TwoRunsGiveIdenticalMetricColumns) {
    ScratchDir dir;
    const auto matrix = kFixtures / "tiny_matrix.yaml";
    for (const char* name : {"first", "second"}) {
        const CliResult run = run_cli("run " + shell_quoted(matrix) + " -o " + shell_quoted(dir / name));
        ASSERT_EQ(run.exit_status, 0) << run.output;
    }
    const auto first = rows_without_timing(dir / "first" / "runs.csv");
    ASSERT_EQ(first.size(), 1u + 32u * 6u);
    EXPECT_EQ(first, rows_without_timing(dir / "second" / "runs.csv"));
    EXPECT_EQ(rows_without_timing(dir / "first" / "leaderboard.csv"),
              rows_without_timing(dir / "second" / "leaderboard.csv"));
    const std::string index = read_text(dir / "first" / "estimates" / "index.csv");
    EXPECT_EQ(index, read_text(dir / "second" / "estimates" / "index.csv"));
    EXPECT_EQ(std::count(index.begin(), index.end(), '\n'), 1 + 2 * 4);  // 2 sensors x 4 configurations
    for (const auto& entry : std::filesystem::directory_iterator(dir / "first" / "estimates"))
        EXPECT_EQ(read_text(entry.path()),
                  read_text(dir / "second" / "estimates" / entry.path().filename()))
            << entry.path();
    EXPECT_EQ(read_text(dir / "first" / "truth" / "short_toy.csv"),
              read_text(dir / "second" / "truth" / "short_toy.csv"));
}

}  // namespace
}  // namespace estbench
