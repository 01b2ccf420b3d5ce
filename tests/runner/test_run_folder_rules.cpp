// What `estbench run` and `estbench leaderboard` refuse, and how they say it.
#include "cli_run.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include <spawn.h>
#include <sys/wait.h>

extern char** environ;

namespace estbench {
namespace {

using namespace testing;

std::string matrix_with(const std::string& estimators_and_more) {
    return "name: rules\nscenarios: [" + (kFixtures / "short_toy.yaml").string() +
           "]\nrates_hz: [50]\ntruth_rate_hz: 1000\nsensors:\n  uniform:\n"
           "    noise: {kind: uniform, bound_rad: 0.01}\nseeds: [1]\n" + estimators_and_more;
}

TEST(RunFolderRules, AFolderWithARunNeedsResume) {
    ScratchDir dir;
    const std::string matrix = shell_quoted(dir.write("m.yaml", matrix_with("estimators: [{plugin: finite_difference}]\n")));
    ASSERT_EQ(run_cli("run " + matrix + " -o " + shell_quoted(dir / "out")).exit_status, 0);
    const CliResult again = run_cli("run " + matrix + " -o " + shell_quoted(dir / "out"));
    EXPECT_EQ(again.exit_status, 1);
    EXPECT_NE(again.output.find("already holds a matrix run"), std::string::npos) << again.output;
    EXPECT_NE(again.output.find("--resume"), std::string::npos) << again.output;
    const CliResult resumed = run_cli("run " + matrix + " -o " + shell_quoted(dir / "out") + " --resume");
    EXPECT_EQ(resumed.exit_status, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("0 to run"), std::string::npos) << resumed.output;
}

TEST(RunFolderRules, OneProcessAtATimePerFolder) {
    ScratchDir dir;
    // A run that takes a while: a plugin that hangs until the 1.5 s limit.
    const auto matrix = dir.write("slow.yaml", matrix_with("estimators: [{plugin: hangs}]\nlimits: {timeout_s: 1.5}\n"));
    std::vector<std::string> arguments{ESTBENCH_CLI, "run", matrix.string(), "-o", (dir / "out").string(),
                                       "--plugin-dir", ESTBENCH_TEST_PLUGIN_DIR};
    std::vector<char*> argv;
    for (auto& a : arguments) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid = 0;
    ASSERT_EQ(posix_spawn(&pid, ESTBENCH_CLI, nullptr, nullptr, argv.data(), environ), 0);
    const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!std::filesystem::exists(dir / "out" / "plan.csv") && std::chrono::steady_clock::now() < give_up)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    const CliResult second = run_cli("run " + shell_quoted(matrix) + " -o " + shell_quoted(dir / "out") +
                                     " --resume --plugin-dir " + shell_quoted(ESTBENCH_TEST_PLUGIN_DIR));
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 2);  // finished; its one run timed out
    EXPECT_EQ(second.exit_status, 1) << second.output;
    EXPECT_NE(second.output.find("is in use by another estbench process (pid " + std::to_string(pid) + ")"),
              std::string::npos)
        << second.output;
    // Once the first has finished, the folder is free again.
    EXPECT_EQ(run_cli("run " + shell_quoted(matrix) + " -o " + shell_quoted(dir / "out") +
                      " --resume --plugin-dir " + shell_quoted(ESTBENCH_TEST_PLUGIN_DIR)).exit_status, 2);
}

TEST(RunFolderRules, MatrixErrorsNameTheFileLineAndKey) {
    ScratchDir dir;
    const CliResult unknown = run_cli("run " + shell_quoted(dir.write("m.yaml", matrix_with("estimator: []\n"))) +
                                      " -o " + shell_quoted(dir / "out"));
    EXPECT_EQ(unknown.exit_status, 1);
    EXPECT_NE(unknown.output.find("m.yaml:9: estimator: unknown key"), std::string::npos) << unknown.output;

    const CliResult parameter = run_cli(
        "run " + shell_quoted(dir.write("p.yaml", matrix_with("estimators:\n  - plugin: kalman\n    parameters: {qq: 1}\n"))) +
        " -o " + shell_quoted(dir / "out2"));
    EXPECT_EQ(parameter.exit_status, 1);
    EXPECT_NE(parameter.output.find("p.yaml:10: estimators[0]"), std::string::npos) << parameter.output;
    EXPECT_NE(parameter.output.find("has no parameter 'qq'"), std::string::npos) << parameter.output;

    const CliResult range = run_cli(
        "run " + shell_quoted(dir.write("r.yaml", matrix_with("estimators:\n  - plugin: kalman\n    parameters: {q: -1}\n"))) +
        " -o " + shell_quoted(dir / "out3"));
    EXPECT_EQ(range.exit_status, 1);
    EXPECT_NE(range.output.find("outside its range"), std::string::npos) << range.output;

    const CliResult keep = run_cli(
        "run " + shell_quoted(dir.write("k.yaml", matrix_with("estimators: [{plugin: kalman}]\nkeep: {sensors: [encoder]}\n"))) +
        " -o " + shell_quoted(dir / "out4"));
    EXPECT_EQ(keep.exit_status, 1);
    EXPECT_NE(keep.output.find("names a sensor that is not in the matrix: 'encoder'"), std::string::npos)
        << keep.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "out4"));  // nothing written for a bad matrix

    const CliResult twice = run_cli(
        "run " + shell_quoted(dir.write("t.yaml", matrix_with("estimators:\n  - plugin: kalman\n  - plugin: kalman\n    parameters: {q: 0.01}\n"))) +
        " -o " + shell_quoted(dir / "out5"));
    EXPECT_EQ(twice.exit_status, 1);
    EXPECT_NE(twice.output.find("is also given by"), std::string::npos) << twice.output;

    const CliResult shard = run_cli("run " + shell_quoted(dir / "m.yaml") + " --shard 3/2");
    EXPECT_NE(shard.exit_status, 0);
}

TEST(RunFolderRules, LeaderboardRefusesFoldersOfDifferentMatrices) {
    ScratchDir dir;
    ASSERT_EQ(run_cli("run " + shell_quoted(dir.write("a.yaml", matrix_with("estimators: [{plugin: finite_difference}]\n"))) +
                      " -o " + shell_quoted(dir / "a")).exit_status, 0);
    ASSERT_EQ(run_cli("run " + shell_quoted(dir.write("b.yaml", matrix_with("estimators: [{plugin: kalman}]\n"))) +
                      " -o " + shell_quoted(dir / "b") + " --cache-dir " + shell_quoted(dir / "a" / "cache")).exit_status, 0);
    const CliResult merge = run_cli("leaderboard " + shell_quoted(dir / "a") + " " + shell_quoted(dir / "b") + " -o " + shell_quoted(dir / "m"));
    EXPECT_EQ(merge.exit_status, 1);
    EXPECT_NE(merge.output.find("not shards of one matrix run"), std::string::npos) << merge.output;
    const CliResult no_output = run_cli("leaderboard " + shell_quoted(dir / "a") + " " + shell_quoted(dir / "b"));
    EXPECT_EQ(no_output.exit_status, 2);
    EXPECT_NE(no_output.output.find("give -o"), std::string::npos) << no_output.output;
    const CliResult not_a_run = run_cli("leaderboard " + shell_quoted(dir.path()));
    EXPECT_EQ(not_a_run.exit_status, 1);
    EXPECT_NE(not_a_run.output.find("has no plan.csv"), std::string::npos) << not_a_run.output;
}

}  // namespace
}  // namespace estbench
