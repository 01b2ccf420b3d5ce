// A resume notices what changed: a new timeout or keep window is named (old -> new) and the runs
// it decides are run again under it, so a folder never mixes results of two settings;
// --retry-failed runs crashed and timed-out runs again; leftovers of killed writers are gone.
#include "cli_run.hpp"

#include "report/atomic_file.hpp"
#include "report/runs_csv.hpp"
#include "results/run_folder_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include <unistd.h>

namespace estbench {
namespace {

using namespace testing;
namespace fs = std::filesystem;

// tiny_matrix.yaml with its scenario path made absolute and `replace` applied to one line.
fs::path tiny_matrix(const ScratchDir& dir, const std::string& name, const std::string& from = "",
                     const std::string& to = "") {
    std::ifstream in(kFixtures / "tiny_matrix.yaml");
    std::string text, line;
    while (std::getline(in, line)) {
        if (line == "  - short_toy.yaml") line = "  - " + (kFixtures / "short_toy.yaml").string();
        if (!from.empty() && line == from) line = to;
        text += line + "\n";
    }
    return dir.write(name, text);
}

TEST(MatrixChanges, ANewTimeoutOrKeepWindowIsNamedAndItsRunsRunAgain) {
    ScratchDir dir;
    const fs::path out = dir / "run";
    const std::string cache = " --cache-dir " + shell_quoted(dir / "cache");
    const CliResult first = run_cli("run " + shell_quoted(tiny_matrix(dir, "a.yaml")) + " -o " + shell_quoted(out) + cache);
    ASSERT_EQ(first.exit_status, 0) << first.output;

    const fs::path timeout = tiny_matrix(dir, "b.yaml", "  timeout_s: 30", "  timeout_s: 20");
    const CliResult second = run_cli("run " + shell_quoted(timeout) + " -o " + shell_quoted(out) + cache + " --resume");
    ASSERT_EQ(second.exit_status, 0) << second.output;
    EXPECT_NE(second.output.find("limits.timeout_s: 30 -> 20"), std::string::npos) << second.output;
    EXPECT_NE(second.output.find("32 to run"), std::string::npos) << second.output;
    EXPECT_EQ(rows_without_timing(out / "runs.csv").size(), 1u + 32u * 6u);

    // Only the kept runs (rate 50, seed 1: 2 cells x 4 configurations) depend on the window.
    const fs::path window = tiny_matrix(dir, "c.yaml", "  window_s: [0, 0.6]", "  window_s: [0, 0.3]");
    const CliResult third = run_cli("run " + shell_quoted(window) + " -o " + shell_quoted(out) + cache + " --resume");
    ASSERT_EQ(third.exit_status, 0) << third.output;
    EXPECT_NE(third.output.find("keep.window_s: 0,0.6 -> 0,0.3"), std::string::npos) << third.output;
    EXPECT_NE(third.output.find("8 to run"), std::string::npos) << third.output;
    CsvRows index(out / "estimates" / "index.csv");
    std::vector<std::string_view> fields;
    index.next(fields);
    std::size_t kept = 0;
    while (index.next(fields)) {
        const auto rows = rows_without_timing(out / "estimates" / std::string(fields[6]));
        const std::string& last_time = rows.back()[0];
        EXPECT_LE(std::stod(last_time), 0.3) << fields[6];
        ++kept;
    }
    EXPECT_EQ(kept, 8u);
}

TEST(MatrixChanges, RetryFailedRunsCrashedAndTimedOutRunsAgain) {
    ScratchDir dir;
    const std::string matrix = shell_quoted(tiny_matrix(dir, "a.yaml"));
    const fs::path whole = dir / "whole", out = dir / "run";
    const std::string cache = " --cache-dir " + shell_quoted(dir / "cache");
    ASSERT_EQ(run_cli("run " + matrix + " -o " + shell_quoted(whole) + cache).exit_status, 0);
    fs::copy(whole, out, fs::copy_options::recursive);
    fs::remove(out / ".lock");
    const auto plan = read_plan(out / "plan.csv");
    for (std::size_t i : {3u, 17u}) {
        std::vector<RunRow> rows = *read_run_result(out, plan[i]);
        for (RunRow& row : rows) {
            row.status = i == 3 ? RunStatus::crashed : RunStatus::timeout;
            row.message = "recorded by the test";
            row.score = RunRow::not_applicable_score();
        }
        write_file_atomically(out / "runs" / (plan[i].run_id + ".csv"), run_result_text(rows));
    }
    const CliResult kept = run_cli("run " + matrix + " -o " + shell_quoted(out) + cache + " --resume");
    EXPECT_EQ(kept.exit_status, 2) << kept.output;  // finished, with failed runs
    EXPECT_NE(kept.output.find("0 to run"), std::string::npos) << kept.output;
    EXPECT_NE(kept.output.find("1 crashed"), std::string::npos) << kept.output;
    EXPECT_NE(kept.output.find("1 timeout"), std::string::npos) << kept.output;

    const CliResult retried = run_cli("run " + matrix + " -o " + shell_quoted(out) + cache + " --resume --retry-failed");
    ASSERT_EQ(retried.exit_status, 0) << retried.output;
    EXPECT_NE(retried.output.find("2 to run"), std::string::npos) << retried.output;
    EXPECT_EQ(rows_without_timing(out / "runs.csv"), rows_without_timing(whole / "runs.csv"));
    EXPECT_EQ(run_cli("run " + matrix + " -o " + shell_quoted(dir / "new") + " --retry-failed").exit_status, 1);
}

TEST(MatrixChanges, LeftoversOfKilledWritersAreRemovedEverywhere) {
    ScratchDir dir;
    const std::string matrix = shell_quoted(tiny_matrix(dir, "a.yaml"));
    const fs::path out = dir / "run";
    ASSERT_EQ(run_cli("run " + matrix + " -o " + shell_quoted(out)).exit_status, 0);
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    const std::string dead = std::string(".tmp-") + host + "-99999999-0";
    const std::vector<fs::path> leftovers{
        out / (".runs.csv" + dead), out / (".leaderboard.csv" + dead), out / (".provenance.json" + dead),
        out / "cache" / (".truth-0123456789abcdef.bin" + dead), out / "truth" / (".short_toy.csv" + dead),
        out / "runs" / (".0123456789abcdef.csv" + dead), out / "estimates" / ".0123456789abcdef.csv.copy"};
    for (const fs::path& file : leftovers) std::ofstream(file) << "half";
    const CliResult resumed = run_cli("run " + matrix + " -o " + shell_quoted(out) + " --resume");
    ASSERT_EQ(resumed.exit_status, 0) << resumed.output;
    for (const fs::path& file : leftovers) EXPECT_FALSE(fs::exists(file)) << file;
}

}  // namespace
}  // namespace estbench
