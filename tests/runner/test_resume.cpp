// Killed with SIGKILL in the middle of a matrix and started again with --resume, the runner
// finishes the remaining runs, keeps the finished ones untouched, and ends with the metric
// columns of an uninterrupted run.
#include "cli_run.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <map>
#include <thread>

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>

extern char** environ;

namespace estbench {
namespace {

using namespace testing;
namespace fs = std::filesystem;

std::size_t result_files(const fs::path& runs) {
    std::size_t n = 0;
    std::error_code error;
    for (const auto& entry : fs::directory_iterator(runs, error))
        if (entry.path().extension() == ".csv" && entry.path().filename().string()[0] != '.') ++n;
    return n;
}

TEST(Resume, AfterAKillFinishesWithTheResultsOfAnUninterruptedRun) {
    ScratchDir dir;
    const auto matrix = (kFixtures / "tiny_matrix.yaml").string();
    const auto cache = (dir / "cache").string();
    const CliResult whole = run_cli("run " + shell_quoted(matrix) + " -o " + shell_quoted(dir / "whole") +
                                    " --cache-dir " + shell_quoted(cache));
    ASSERT_EQ(whole.exit_status, 0) << whole.output;

    // Start the interrupted run (one worker, so that it takes long enough) and kill it once a
    // few results are on disk.
    const fs::path out = dir / "interrupted";
    std::vector<std::string> arguments{ESTBENCH_CLI, "run", matrix, "-o", out.string(),
                                       "--jobs", "1", "--cache-dir", cache};
    std::vector<char*> argv;
    for (auto& a : arguments) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, ESTBENCH_CLI, nullptr, nullptr, argv.data(), environ), 0);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (result_files(out / "runs") < 4 && std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the workers die with it
    const std::size_t done_before = result_files(out / "runs");
    ASSERT_GE(done_before, 4u);
    ASSERT_LT(done_before, 32u) << "the run finished before it could be killed";
    EXPECT_FALSE(fs::exists(out / "runs.csv"));

    std::map<fs::path, std::pair<ino_t, std::int64_t>> before;
    for (const auto& entry : fs::directory_iterator(out / "runs")) {
        struct stat s {};
        ::stat(entry.path().c_str(), &s);
        before[entry.path()] = {s.st_ino, static_cast<std::int64_t>(s.st_mtim.tv_nsec) + s.st_mtim.tv_sec * 1000000000LL};
    }

    const CliResult again = run_cli("run " + shell_quoted(matrix) + " -o " + shell_quoted(out) + " --resume --cache-dir " + shell_quoted(cache));
    ASSERT_EQ(again.exit_status, 0) << again.output;
    EXPECT_NE(again.output.find("already done"), std::string::npos) << again.output;
    EXPECT_EQ(result_files(out / "runs"), 32u);
    for (const auto& [file, identity] : before) {
        if (file.extension() != ".csv" || file.filename().string()[0] == '.') continue;
        struct stat s {};
        ASSERT_EQ(::stat(file.c_str(), &s), 0) << file;
        EXPECT_EQ(s.st_ino, identity.first) << file << " was written again";
    }
    EXPECT_EQ(rows_without_timing(out / "runs.csv"), rows_without_timing(dir / "whole" / "runs.csv"));
    EXPECT_EQ(rows_without_timing(out / "leaderboard.csv"),
              rows_without_timing(dir / "whole" / "leaderboard.csv"));
    EXPECT_EQ(read_text(out / "estimates" / "index.csv"), read_text(dir / "whole" / "estimates" / "index.csv"));
}

// SIGINT (Ctrl-C) and SIGTERM (a scheduler's stop) end the run with status 128 + the signal
// and a message that says how many runs have a result and the command that finishes the rest;
// no run is recorded as killed, and --resume then ends with an uninterrupted run's results.
TEST(Resume, SigintAndSigtermSayWhereTheRunStoppedAndResumeFinishes) {
    ScratchDir dir;
    const auto matrix = (kFixtures / "tiny_matrix.yaml").string();
    const auto cache = (dir / "cache").string();
    const CliResult whole = run_cli("run " + shell_quoted(matrix) + " -o " + shell_quoted(dir / "whole") +
                                    " --cache-dir " + shell_quoted(cache));
    ASSERT_EQ(whole.exit_status, 0) << whole.output;
    for (const int signal_number : {SIGINT, SIGTERM}) {
        const fs::path out = dir / ("stopped" + std::to_string(signal_number));
        const fs::path log = dir / ("stopped" + std::to_string(signal_number) + ".log");
        std::vector<std::string> arguments{ESTBENCH_CLI, "run", matrix, "-o", out.string(),
                                           "--jobs", "1", "--cache-dir", cache};
        std::vector<char*> argv;
        for (auto& a : arguments) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t files;
        posix_spawn_file_actions_init(&files);
        posix_spawn_file_actions_addopen(&files, 2, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        pid_t pid = 0;
        ASSERT_EQ(posix_spawn(&pid, ESTBENCH_CLI, &files, nullptr, argv.data(), environ), 0);
        posix_spawn_file_actions_destroy(&files);
        const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(30);
        while (result_files(out / "runs") < 4 && std::chrono::steady_clock::now() < give_up)
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        ::kill(pid, signal_number);
        int status = 0;
        ::waitpid(pid, &status, 0);
        const std::string said = read_text(log);
        ASSERT_TRUE(WIFEXITED(status)) << said;
        EXPECT_EQ(WEXITSTATUS(status), 128 + signal_number) << said;
        EXPECT_NE(said.find(signal_number == SIGINT ? "stopped by SIGINT" : "stopped by SIGTERM"), std::string::npos) << said;
        EXPECT_NE(said.find("runs of this shard have a result in " + out.string()), std::string::npos) << said;
        EXPECT_NE(said.find("--resume"), std::string::npos) << said;
        for (const auto& entry : fs::directory_iterator(out / "runs")) {
            EXPECT_EQ(read_text(entry.path()).find(",crashed,"), std::string::npos) << entry.path();
            EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << entry.path();
        }
        const CliResult again = run_cli("run " + shell_quoted(matrix) + " -o " + shell_quoted(out) +
                                        " --resume --cache-dir " + shell_quoted(cache));
        ASSERT_EQ(again.exit_status, 0) << again.output;
        EXPECT_EQ(rows_without_timing(out / "runs.csv"), rows_without_timing(dir / "whole" / "runs.csv"));
    }
}

}  // namespace
}  // namespace estbench
