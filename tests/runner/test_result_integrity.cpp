// Damaged per-run files are never used: a result file cut to its header and three rows, cut by
// its last bytes, or with one digit of a metric changed, and a kept-estimates file cut in half,
// are each named by `estbench leaderboard` (exit status 5, no table written) and run again by
// `--resume`, which then ends with the tables and kept estimates of the undamaged run.
#include "cli_run.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

namespace estbench {
namespace {

using namespace testing;
namespace fs = std::filesystem;

constexpr int kDamagedExit = 5;

std::vector<fs::path> csv_files(const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir))
        if (entry.path().extension() == ".csv" && entry.path().filename() != "index.csv")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    return files;
}

void overwrite(const fs::path& file, const std::string& text) {
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

// The text up to the end of its line number `lines` (1-based), without the rest.
std::string first_lines(const std::string& text, std::size_t lines) {
    std::size_t at = 0;
    for (std::size_t i = 0; i < lines; ++i) at = text.find('\n', at) + 1;
    return text.substr(0, at);
}

TEST(ResultIntegrity, DamagedFilesAreNamedByTheLeaderboardAndRunAgainByResume) {
    ScratchDir dir;
    const std::string matrix = shell_quoted(kFixtures / "tiny_matrix.yaml");
    const fs::path whole = dir / "whole";
    const CliResult run = run_cli("run " + matrix + " -o " + shell_quoted(whole));
    ASSERT_EQ(run.exit_status, 0) << run.output;
    const fs::path out = dir / "damaged";
    fs::copy(whole, out, fs::copy_options::recursive);
    fs::remove(out / ".lock");

    const auto kept = csv_files(out / "estimates");
    ASSERT_GE(kept.size(), 1u);
    std::vector<fs::path> results;
    for (const fs::path& file : csv_files(out / "runs"))
        if (file.filename() != kept[0].filename()) results.push_back(file);
    ASSERT_GE(results.size(), 3u);

    const std::string a = read_text(results[0]);
    overwrite(results[0], first_lines(a, 4));           // header + 3 of 6 rows
    const std::string b = read_text(results[1]);
    overwrite(results[1], b.substr(0, b.size() - 4));   // its last 4 bytes cut
    std::string c = read_text(results[2]);
    const auto digit = c.find_first_of("123456789", c.find(",ok,"));
    c[digit] = c[digit] == '9' ? '8' : static_cast<char>(c[digit] + 1);  // one digit of a metric
    overwrite(results[2], c);
    const std::string k = read_text(kept[0]);
    overwrite(kept[0], k.substr(0, k.size() / 2));      // kept estimates cut in half

    const std::string runs_before = read_text(out / "runs.csv");
    const CliResult board = run_cli("leaderboard " + shell_quoted(out));
    EXPECT_EQ(board.exit_status, kDamagedExit) << board.output;
    for (const fs::path& file : {results[0], results[1], results[2], kept[0]})
        EXPECT_NE(board.output.find(file.string()), std::string::npos) << file << " not named:\n" << board.output;
    EXPECT_NE(board.output.find("4 damaged files"), std::string::npos) << board.output;
    EXPECT_EQ(read_text(out / "runs.csv"), runs_before) << "a table was written from damaged files";

    const CliResult resumed = run_cli("run " + matrix + " -o " + shell_quoted(out) + " --resume");
    ASSERT_EQ(resumed.exit_status, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("4 to run"), std::string::npos) << resumed.output;
    EXPECT_EQ(rows_without_timing(out / "runs.csv"), rows_without_timing(whole / "runs.csv"));
    EXPECT_EQ(rows_without_timing(out / "leaderboard.csv"), rows_without_timing(whole / "leaderboard.csv"));
    EXPECT_EQ(read_text(kept[0]), read_text(whole / "estimates" / kept[0].filename()));
    const CliResult board_again = run_cli("leaderboard " + shell_quoted(out));
    EXPECT_EQ(board_again.exit_status, 0) << board_again.output;
}

}  // namespace
}  // namespace estbench
