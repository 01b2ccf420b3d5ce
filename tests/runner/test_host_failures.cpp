// Host failures are not results: a truth cache that cannot be written, a table that cannot be
// written, a disk that fills up in the middle of a matrix stop the run with exit status 4 and
// a message saying how to resume; no run is recorded as failed because of it, no temporary
// file stays, and once the cause is gone `--resume` ends with the results of an uninterrupted
// run. Write failures are injected with RLIMIT_FSIZE (no root needed: `ulimit -f`, SIGXFSZ
// ignored so that write() fails with EFBIG), and, when the test may mount one, with a small
// tmpfs that fills up mid-run.
#include "cli_run.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <unistd.h>

namespace estbench {
namespace {

using namespace testing;
namespace fs = std::filesystem;

constexpr int kHostFailureExit = 4;


std::string cli() { return shell_quoted(fs::path(ESTBENCH_CLI)); }

// `estbench run` with every file it writes limited to `kib` KiB.
std::string limited_run(std::size_t kib, const std::string& arguments) {
    return "trap '' XFSZ; ulimit -f " + std::to_string(kib) + "; " + cli() + " run " + arguments;
}

std::size_t count_files(const fs::path& dir, const std::string& needle) {
    std::size_t n = 0;
    std::error_code error;
    for (auto it = fs::recursive_directory_iterator(dir, error); it != fs::recursive_directory_iterator(); ++it)
        if (it->path().filename().string().find(needle) != std::string::npos) ++n;
    return n;
}

// tiny_matrix.yaml without kept estimates, scenario path made absolute.
fs::path matrix_without_keep(const ScratchDir& dir) {
    std::ifstream in(kFixtures / "tiny_matrix.yaml");
    std::string text, line;
    while (std::getline(in, line)) {
        if (line.rfind("keep:", 0) == 0) break;
        if (line == "  - short_toy.yaml") line = "  - " + (kFixtures / "short_toy.yaml").string();
        text += line + "\n";
    }
    return dir.write("nokeep.yaml", text + "keep: none\n");
}

TEST(HostFailures, ATruthCacheThatCannotBeWrittenRecordsNoRunAndResumeFinishes) {
    ScratchDir dir;
    const std::string matrix = shell_quoted(kFixtures / "tiny_matrix.yaml");
    const CliResult whole = run_cli("run " + matrix + " -o " + shell_quoted(dir / "whole"));
    ASSERT_EQ(whole.exit_status, 0) << whole.output;

    // The truth cache (about 170 KiB) cannot be written under a 64 KiB file-size limit.
    const fs::path out = dir / "limited";
    const CliResult failed = run_shell(limited_run(64, matrix + " -o " + shell_quoted(out)));
    EXPECT_EQ(failed.exit_status, kHostFailureExit) << failed.output;
    EXPECT_NE(failed.output.find("host failure"), std::string::npos) << failed.output;
    EXPECT_NE(failed.output.find("could not be cached"), std::string::npos) << failed.output;
    EXPECT_NE(failed.output.find("--resume"), std::string::npos) << failed.output;
    EXPECT_EQ(count_files(out / "runs", ".csv"), 0u) << "a run was recorded for a host failure";
    EXPECT_EQ(count_files(out, ".tmp-"), 0u);
    EXPECT_FALSE(fs::exists(out / "runs.csv"));

    const CliResult resumed = run_cli("run " + matrix + " -o " + shell_quoted(out) + " --resume");
    ASSERT_EQ(resumed.exit_status, 0) << resumed.output;
    EXPECT_EQ(rows_without_timing(out / "runs.csv"), rows_without_timing(dir / "whole" / "runs.csv"));
    EXPECT_EQ(rows_without_timing(out / "leaderboard.csv"), rows_without_timing(dir / "whole" / "leaderboard.csv"));
}

TEST(HostFailures, ATableThatCannotBeWrittenStopsWithExitFourAndResumeWritesIt) {
    ScratchDir dir;
    const std::string matrix = shell_quoted(matrix_without_keep(dir));
    const std::string cache = " --cache-dir " + shell_quoted(dir / "cache");
    const CliResult whole = run_cli("run " + matrix + " -o " + shell_quoted(dir / "whole") + cache);
    ASSERT_EQ(whole.exit_status, 0) << whole.output;

    // Every per-run file (about 2.5 KiB) fits in 64 KiB; runs.csv (about 70 KiB) does not.
    const fs::path out = dir / "limited";
    const CliResult failed = run_shell(limited_run(64, matrix + " -o " + shell_quoted(out) + cache));
    EXPECT_EQ(failed.exit_status, kHostFailureExit) << failed.output;
    EXPECT_NE(failed.output.find("runs.csv"), std::string::npos) << failed.output;
    EXPECT_EQ(count_files(out / "runs", ".csv"), 32u);
    EXPECT_EQ(count_files(out, ".tmp-"), 0u);

    const CliResult resumed = run_cli("run " + matrix + " -o " + shell_quoted(out) + cache + " --resume");
    ASSERT_EQ(resumed.exit_status, 0) << resumed.output;
    EXPECT_NE(resumed.output.find("0 to run"), std::string::npos) << resumed.output;
    EXPECT_EQ(rows_without_timing(out / "runs.csv"), rows_without_timing(dir / "whole" / "runs.csv"));
}

bool can_mount_tmpfs() {
    return ::geteuid() == 0 &&
           std::system("unshare --mount --propagation private sh -c 'mount -t tmpfs -o size=64k tmpfs /mnt' "
                       ">/dev/null 2>&1") == 0;
}

// The disk fills up after about ten of the 32 result files; space is freed (the tmpfs grown);
// --resume ends with every run ok and the tables of an uninterrupted run. With the truth cache
// inside the folder, the cache's write is what fails; both must resume.
TEST(HostFailures, DiskFullMidRunThenSpaceFreedThenResumeGivesAnUninterruptedRunsResults) {
    if (!can_mount_tmpfs()) GTEST_SKIP() << "needs root and unshare(1) to mount a small tmpfs";
    ScratchDir dir;
    const fs::path matrix = matrix_without_keep(dir);
    const std::string cache = " --cache-dir " + shell_quoted(dir / "cache");
    const CliResult whole = run_cli("run " + shell_quoted(matrix) + " -o " + shell_quoted(dir / "whole") + cache);
    ASSERT_EQ(whole.exit_status, 0) << whole.output;

    const fs::path mount = dir / "mnt";
    fs::create_directories(mount);
    const std::string run = cli() + " run " + shell_quoted(matrix) + " -o " + shell_quoted(mount / "run") + " -j 2";
    for (const std::string& where_cache : {cache, std::string()}) {
        // 64 KiB: the plan, the matrix copy, the settings and ten result files (a page each).
        const std::string size = where_cache.empty() ? "128k" : "64k";
        const CliResult r = run_shell(
            "unshare --mount --propagation private sh -c \"mount -t tmpfs -o size=" + size + " tmpfs " +
            shell_quoted(mount) + " && " + run + where_cache + "; echo first=\\$?; ls " +
            shell_quoted(mount / "run" / "runs") + " | wc -l | sed s/^/files=/; cat " +
            shell_quoted(mount / "run" / "runs") + "/*.csv 2>/dev/null | grep -c -v -e ',ok,' -e '^#end' -e '^estimator,' "
            "| sed s/^/not_ok=/; mount -o remount,size=16m " + shell_quoted(mount) + " && " + run + where_cache +
            " --resume; echo second=\\$?; find " + shell_quoted(mount) + " -name '*.tmp-*' | wc -l | sed s/^/tmp=/; cp " +
            shell_quoted(mount / "run" / "runs.csv") + " " + shell_quoted(dir / "resumed.csv") + "\"");
        SCOPED_TRACE(where_cache.empty() ? "truth cache in the run folder" : "truth cache elsewhere");
        EXPECT_NE(r.output.find("first=4"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("not_ok=0"), std::string::npos) << "a run recorded as failed:\n" << r.output;
        EXPECT_NE(r.output.find("second=0"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("tmp=0"), std::string::npos) << r.output;
        if (!where_cache.empty())
            EXPECT_EQ(r.output.find("files=0\n"), std::string::npos) << "the disk filled before any run:\n" << r.output;
        EXPECT_EQ(rows_without_timing(dir / "resumed.csv"), rows_without_timing(dir / "whole" / "runs.csv"));
        fs::remove(dir / "resumed.csv");
    }
}

}  // namespace
}  // namespace estbench
