// A forked child process that reports to its parent through a pipe. The runner isolates every
// estimator run this way: whatever the plugin does (crash, hang, abort), only the child dies.
// Children die with their parent (PR_SET_PDEATHSIG), so a killed runner leaves no orphans
// writing into the run folder. Each child leads a process group of its own, and the whole group
// is killed when the child ends, so processes a plugin forks do not outlive it. Optional limits
// bound the child's address space (RLIMIT_AS) and CPU time (RLIMIT_CPU).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace estbench {

// Resource limits applied in the child before its body runs. Empty: no limit.
struct ChildLimits {
    std::optional<std::uint64_t> memory_bytes;  // RLIMIT_AS (address space)
    std::optional<double> cpu_time_s;           // RLIMIT_CPU soft limit (SIGXCPU), hard + 1 s
};

// How a child ended.
struct ChildOutcome {
    enum class Kind { exited, signaled, timed_out };
    Kind kind = Kind::exited;
    int exit_code = 0;  // exited
    int signal = 0;     // signaled (timed_out children are killed with SIGKILL)
    std::string output; // everything the child wrote to its pipe
    // From wait4's rusage: peak resident memory and CPU time (user + system) of the child.
    std::uint64_t max_resident_bytes = 0;
    double cpu_time_s = 0.0;
    // The parent's own address-space size and resident size when it forked the child: the
    // child starts with these, so its growth is max_resident_bytes - start_resident_bytes.
    std::uint64_t start_virtual_bytes = 0;
    std::uint64_t start_resident_bytes = 0;

    bool succeeded() const { return kind == Kind::exited && exit_code == 0; }
    // For a child whose work failed: true when it most likely failed because of its memory
    // limit: it grew its resident memory to within 25 % of what the limit left it (an
    // allocation near the limit then failed, and the child crashed or reported the failure).
    bool reached_memory_limit(const ChildLimits& limits) const;
    // True when the child was stopped by its CPU-time limit (SIGXCPU, or SIGKILL at the hard
    // limit after using at least the soft limit).
    bool exceeded_cpu_time(const ChildLimits& limits) const;
    // "was killed by signal 11 (Segmentation fault)", "exited with status 3", ...
    std::string describe() const;
};

class ChildProcess {
public:
    // Forks; the child runs body(fd) with fd the write end of the pipe, then _exit()s with the
    // value it returns (an exception escaping body gives exit status 70 and its message on the
    // pipe). `close_in_child` are file descriptors the child must not hold (the parent's ends
    // of other children's pipes). Throws std::system_error if fork or pipe fails.
    static ChildProcess start(const std::function<int(int fd)>& body,
                              const std::vector<int>& close_in_child = {},
                              const ChildLimits& limits = {});

    ChildProcess(ChildProcess&& other) noexcept;
    ChildProcess& operator=(ChildProcess&& other) noexcept;
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;
    // Kills and reaps a child that is still running.
    ~ChildProcess();

    pid_t pid() const { return pid_; }
    int fd() const { return fd_; }  // the read end, for poll(); -1 once the pipe is closed

    // Reads what is available without blocking; returns false at end of file (the child
    // closed its end: it has exited or is about to).
    bool read_available();
    // New complete lines received since the last call (without their '\n').
    std::vector<std::string> take_lines();
    const std::string& output() const { return output_; }

    // Blocks until the child has exited (not merely closed its pipe: a process it forked may
    // hold the pipe open) or the deadline; on the deadline, kills the child. Then reads what is
    // left in the pipe, kills the child's process group and reaps the child. Use for one child
    // at a time.
    ChildOutcome wait(std::optional<std::chrono::steady_clock::time_point> deadline);
    // After read_available() returned false: reaps the child (blocking briefly).
    ChildOutcome reap();
    void kill_now();

private:
    ChildProcess(pid_t pid, int fd) : pid_(pid), fd_(fd) {}
    bool has_exited() const;  // the child is a zombie (waitid WNOWAIT: not reaped yet)
    void close_pipe();
    void close_exit_fd();
    ChildOutcome finish(bool timed_out);

    pid_t pid_ = -1;
    int fd_ = -1;
    // A pidfd, readable once the child has exited, so that wait() sleeps until then (-1 where
    // the kernel has none: the exit is then polled every millisecond).
    int exit_fd_ = -1;
    std::string output_;
    std::size_t lines_taken_ = 0;  // offset in output_ up to which lines were taken
    bool killed_ = false;
    std::uint64_t start_virtual_bytes_ = 0;
    std::uint64_t start_resident_bytes_ = 0;
};

// Writes all of `text` to fd (retrying on partial writes). Returns false on error.
bool write_all(int fd, const std::string& text);

}  // namespace estbench
