// An exclusive lock on a run folder for as long as one `estbench run` or `estbench
// leaderboard` writes into it, so that two processes never interleave their work in one folder.
// It is an flock() on <dir>/.lock: released by the kernel when the holder dies, however it
// dies, so a killed run never leaves a stale lock behind for --resume.
#pragma once

#include <filesystem>

namespace estbench {

class FolderLock {
public:
    // Creates the folder if needed and takes the lock. Throws RunnerError naming the folder and
    // the other process's id when another process holds it.
    explicit FolderLock(const std::filesystem::path& dir);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

    // The lock file's descriptor: worker processes must close it (they die with their parent,
    // but they should not extend the lock past it).
    int fd() const { return fd_; }

private:
    int fd_ = -1;
};

}  // namespace estbench
