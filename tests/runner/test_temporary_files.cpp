// Leftover temporary files: all of them go in a folder only this process writes; in a shared
// cache only those of writers that are gone, never a live writer's file nor a real file.
#include "runner/temporary_files.hpp"

#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <string>

#include <unistd.h>

namespace estbench {
namespace {

using testing::ScratchDir;
namespace fs = std::filesystem;

std::string host() {
    char name[256] = {};
    ::gethostname(name, sizeof name - 1);
    return name;
}

// A pid that no process has: beyond the kernel's pid_max (at most 2^22).
constexpr const char* kDeadPid = "99999999";

TEST(TemporaryFiles, InAFolderOfOurOwnEveryLeftoverGoes) {
    ScratchDir dir;
    dir.write(".runs.csv.tmp-" + host() + "-" + std::to_string(::getpid()) + "-0", "half");
    dir.write(".leaderboard.csv.tmp-other-host-12-3", "half");
    dir.write(".short_toy.csv.copy", "half");
    dir.write("runs.csv", "whole");
    dir.write(".lock", "");
    EXPECT_EQ(remove_temporary_files(dir.path(), TemporaryFileOwners::any), 3u);
    EXPECT_TRUE(fs::exists(dir / "runs.csv"));
    EXPECT_TRUE(fs::exists(dir / ".lock"));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 2);
}

TEST(TemporaryFiles, InASharedCacheOnlyDeadWritersLeftoversGo) {
    ScratchDir dir;
    const std::string dead = ".truth-ab.bin.tmp-" + host() + "-" + kDeadPid + "-0";
    const std::string live = ".truth-cd.bin.tmp-" + host() + "-" + std::to_string(::getpid()) + "-1";
    const std::string elsewhere = ".truth-ef.bin.tmp-not-" + host() + "-" + kDeadPid + "-2";
    for (const std::string& name : {dead, live, elsewhere}) dir.write(name, "half");
    dir.write("truth-ab.bin", "whole");
    EXPECT_EQ(remove_temporary_files(dir.path(), TemporaryFileOwners::dead_on_this_host), 1u);
    EXPECT_FALSE(fs::exists(dir / dead));
    EXPECT_TRUE(fs::exists(dir / live));
    EXPECT_TRUE(fs::exists(dir / elsewhere));
    EXPECT_TRUE(fs::exists(dir / "truth-ab.bin"));
}

TEST(TemporaryFiles, AMissingFolderIsNothingToRemove) {
    ScratchDir dir;
    EXPECT_EQ(remove_temporary_files(dir / "absent", TemporaryFileOwners::any), 0u);
}

}  // namespace
}  // namespace estbench
