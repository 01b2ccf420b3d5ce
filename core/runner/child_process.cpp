#include "runner/child_process.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>
#include <system_error>
#include <thread>

#include <fcntl.h>
#include <poll.h>
#include <sys/syscall.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace estbench {

namespace {

// VmSize and VmRSS of this process from /proc/self/status, in bytes (0 when unknown).
void own_memory(std::uint64_t& virtual_bytes, std::uint64_t& resident_bytes) {
    virtual_bytes = resident_bytes = 0;
    std::ifstream in("/proc/self/status");
    std::string key;
    std::uint64_t kib = 0;
    std::string unit;
    while (in >> key) {
        if (key == "VmSize:" && in >> kib >> unit) virtual_bytes = kib * 1024;
        else if (key == "VmRSS:" && in >> kib >> unit) resident_bytes = kib * 1024;
        else in.ignore(1 << 16, '\n');
    }
}

// In the child, before its body: the limits, or a message on the pipe and exit status 72.
void apply_limits(const ChildLimits& limits, int fd) {
    if (limits.memory_bytes) {
        const rlimit limit{*limits.memory_bytes, *limits.memory_bytes};
        if (::setrlimit(RLIMIT_AS, &limit) != 0) {
            write_all(fd, std::string("\nchild failed: setrlimit(RLIMIT_AS): ") + std::strerror(errno) + "\n");
            ::_exit(72);
        }
    }
    if (limits.cpu_time_s) {
        const auto soft = static_cast<rlim_t>(std::max(1.0, std::ceil(*limits.cpu_time_s)));
        const rlimit limit{soft, soft + 1};
        if (::setrlimit(RLIMIT_CPU, &limit) != 0) {
            write_all(fd, std::string("\nchild failed: setrlimit(RLIMIT_CPU): ") + std::strerror(errno) + "\n");
            ::_exit(72);
        }
    }
}

}  // namespace

bool ChildOutcome::reached_memory_limit(const ChildLimits& limits) const {
    if (!limits.memory_bytes || kind == Kind::timed_out) return false;
    if (*limits.memory_bytes <= start_virtual_bytes) return true;  // no room at all
    const double room = static_cast<double>(*limits.memory_bytes - start_virtual_bytes);
    const double growth = max_resident_bytes > start_resident_bytes
                              ? static_cast<double>(max_resident_bytes - start_resident_bytes)
                              : 0.0;
    return growth >= 0.75 * room;
}

bool ChildOutcome::exceeded_cpu_time(const ChildLimits& limits) const {
    if (!limits.cpu_time_s || kind != Kind::signaled) return false;
    return signal == SIGXCPU || (signal == SIGKILL && cpu_time_s >= *limits.cpu_time_s);
}

std::string ChildOutcome::describe() const {
    switch (kind) {
        case Kind::exited:
            return "exited with status " + std::to_string(exit_code);
        case Kind::signaled: {
            const char* name = ::strsignal(signal);
            return "was killed by signal " + std::to_string(signal) + " (" +
                   (name != nullptr ? name : "unknown") + ")";
        }
        case Kind::timed_out:
            return "was killed at its time limit";
    }
    return "unknown";
}

bool write_all(int fd, const std::string& text) {
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
        if (n < 0) {
            if (errno == EINTR) continue;
            return false;
        }
        written += static_cast<std::size_t>(n);
    }
    return true;
}

ChildProcess ChildProcess::start(const std::function<int(int fd)>& body,
                                 const std::vector<int>& close_in_child,
                                 const ChildLimits& limits) {
    int ends[2];
    if (::pipe2(ends, O_CLOEXEC) != 0)
        throw std::system_error(errno, std::generic_category(), "pipe");
    const pid_t parent = ::getpid();
    std::uint64_t start_virtual = 0, start_resident = 0;
    if (limits.memory_bytes) own_memory(start_virtual, start_resident);
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int saved = errno;
        ::close(ends[0]);
        ::close(ends[1]);
        throw std::system_error(saved, std::generic_category(), "fork");
    }
    if (pid == 0) {
        // The child: die with the parent, hold no other pipe, run, and leave without running
        // the parent's atexit handlers or static destructors.
        ::prctl(PR_SET_PDEATHSIG, SIGKILL);
        if (::getppid() != parent) ::_exit(71);  // the parent died before prctl
        // A process group of its own: whatever the body forks is killed with it at the end.
        ::setpgid(0, 0);
        // Ctrl-C reaches the whole process group: only the runner should act on it (its death
        // then kills every worker), so that no run is recorded as killed by SIGINT.
        ::signal(SIGINT, SIG_IGN);
        ::signal(SIGTERM, SIG_IGN);
        ::signal(SIGHUP, SIG_IGN);
        ::close(ends[0]);
        for (int fd : close_in_child) ::close(fd);
        apply_limits(limits, ends[1]);
        int code = 70;
        try {
            code = body(ends[1]);
        } catch (const std::exception& e) {
            write_all(ends[1], std::string("\nchild failed: ") + e.what() + "\n");
        } catch (...) {
            write_all(ends[1], "\nchild failed: unknown exception\n");
        }
        ::close(ends[1]);
        ::_exit(code);
    }
    ::setpgid(pid, pid);  // also here, so that the group exists before we might signal it
    ::close(ends[1]);
    ::fcntl(ends[0], F_SETFL, ::fcntl(ends[0], F_GETFL) | O_NONBLOCK);
    ChildProcess child(pid, ends[0]);
    child.exit_fd_ = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));  // Linux 5.3
    child.start_virtual_bytes_ = start_virtual;
    child.start_resident_bytes_ = start_resident;
    return child;
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept { *this = std::move(other); }

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
    if (this != &other) {
        if (pid_ > 0) {
            kill_now();
            finish(false);
        }
        close_pipe();
        close_exit_fd();
        pid_ = other.pid_;
        fd_ = other.fd_;
        exit_fd_ = other.exit_fd_;
        output_ = std::move(other.output_);
        lines_taken_ = other.lines_taken_;
        killed_ = other.killed_;
        start_virtual_bytes_ = other.start_virtual_bytes_;
        start_resident_bytes_ = other.start_resident_bytes_;
        other.pid_ = -1;
        other.fd_ = -1;
        other.exit_fd_ = -1;
    }
    return *this;
}

ChildProcess::~ChildProcess() {
    if (pid_ > 0) {
        kill_now();
        finish(false);
    }
    close_pipe();
    close_exit_fd();
}

void ChildProcess::close_pipe() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
}

void ChildProcess::close_exit_fd() {
    if (exit_fd_ >= 0) ::close(exit_fd_);
    exit_fd_ = -1;
}

bool ChildProcess::read_available() {
    if (fd_ < 0) return false;
    char buffer[1 << 14];
    while (true) {
        const ssize_t n = ::read(fd_, buffer, sizeof buffer);
        if (n > 0) {
            output_.append(buffer, static_cast<std::size_t>(n));
            continue;
        }
        if (n == 0) {
            close_pipe();
            return false;
        }
        if (errno == EINTR) continue;
        if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
        close_pipe();
        return false;
    }
}

std::vector<std::string> ChildProcess::take_lines() {
    std::vector<std::string> lines;
    std::size_t end;
    while ((end = output_.find('\n', lines_taken_)) != std::string::npos) {
        lines.push_back(output_.substr(lines_taken_, end - lines_taken_));
        lines_taken_ = end + 1;
    }
    return lines;
}

void ChildProcess::kill_now() {
    if (pid_ > 0 && !killed_) {
        ::kill(pid_, SIGKILL);
        killed_ = true;
    }
}

bool ChildProcess::has_exited() const {
    if (pid_ <= 0) return true;
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOHANG | WNOWAIT) != 0)
        return errno == ECHILD;
    return info.si_pid == pid_;
}

ChildOutcome ChildProcess::wait(std::optional<std::chrono::steady_clock::time_point> deadline) {
    bool timed_out = false;
    while (true) {
        const bool open = read_available();
        if (has_exited()) break;
        // The pipe closes a little before the exit (and a process the child forked may keep it
        // open after): without a pidfd the exit is polled. A 5 ms poll here cost the speed
        // matrix about 7 % of its wall time.
        int wait_ms = open || exit_fd_ >= 0 ? 100 : 1;
        if (deadline) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                *deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) {
                timed_out = true;
                break;
            }
            wait_ms = static_cast<int>(std::min<long long>(left.count() + 1, wait_ms));
        }
        pollfd p[2];
        nfds_t count = 0;
        if (open) p[count++] = {fd_, POLLIN, 0};
        if (exit_fd_ >= 0) p[count++] = {exit_fd_, POLLIN, 0};
        if (count > 0) {
            const int ready = ::poll(p, count, wait_ms);
            if (ready < 0 && errno != EINTR) break;
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(wait_ms));
        }
    }
    if (timed_out) kill_now();
    read_available();  // what the child wrote before it exited
    return finish(timed_out);
}

ChildOutcome ChildProcess::reap() { return finish(false); }

ChildOutcome ChildProcess::finish(bool timed_out) {
    ChildOutcome outcome;
    outcome.output = output_;
    if (pid_ <= 0) return outcome;
    // Wait for the child's exit without reaping it, then kill its process group (what a plugin
    // forked) while the child's pid, the group's id, cannot be reused; then reap.
    siginfo_t info{};
    while (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
    }
    ::kill(-pid_, SIGKILL);
    int status = 0;
    rusage usage{};
    pid_t done;
    do {
        done = ::wait4(pid_, &status, 0, &usage);
    } while (done < 0 && errno == EINTR);
    pid_ = -1;
    close_pipe();
    close_exit_fd();
    outcome.max_resident_bytes = static_cast<std::uint64_t>(usage.ru_maxrss) * 1024;  // KiB
    outcome.cpu_time_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    outcome.start_virtual_bytes = start_virtual_bytes_;
    outcome.start_resident_bytes = start_resident_bytes_;
    if (timed_out) {
        outcome.kind = ChildOutcome::Kind::timed_out;
        outcome.signal = SIGKILL;
    } else if (done > 0 && WIFSIGNALED(status)) {
        outcome.kind = ChildOutcome::Kind::signaled;
        outcome.signal = WTERMSIG(status);
    } else {
        outcome.kind = ChildOutcome::Kind::exited;
        outcome.exit_code = done > 0 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    return outcome;
}

}  // namespace estbench
