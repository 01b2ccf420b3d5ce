#include "runner/child_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <exception>
#include <system_error>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace estbench {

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
                                 const std::vector<int>& close_in_child) {
    int ends[2];
    if (::pipe2(ends, O_CLOEXEC) != 0)
        throw std::system_error(errno, std::generic_category(), "pipe");
    const pid_t parent = ::getpid();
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
        // Ctrl-C reaches the whole process group: only the runner should act on it (its death
        // then kills every worker), so that no run is recorded as killed by SIGINT.
        ::signal(SIGINT, SIG_IGN);
        ::signal(SIGTERM, SIG_IGN);
        ::signal(SIGHUP, SIG_IGN);
        ::close(ends[0]);
        for (int fd : close_in_child) ::close(fd);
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
    ::close(ends[1]);
    ::fcntl(ends[0], F_SETFL, ::fcntl(ends[0], F_GETFL) | O_NONBLOCK);
    return ChildProcess(pid, ends[0]);
}

ChildProcess::ChildProcess(ChildProcess&& other) noexcept { *this = std::move(other); }

ChildProcess& ChildProcess::operator=(ChildProcess&& other) noexcept {
    if (this != &other) {
        if (pid_ > 0) {
            kill_now();
            finish(false);
        }
        close_pipe();
        pid_ = other.pid_;
        fd_ = other.fd_;
        output_ = std::move(other.output_);
        lines_taken_ = other.lines_taken_;
        killed_ = other.killed_;
        other.pid_ = -1;
        other.fd_ = -1;
    }
    return *this;
}

ChildProcess::~ChildProcess() {
    if (pid_ > 0) {
        kill_now();
        finish(false);
    }
    close_pipe();
}

void ChildProcess::close_pipe() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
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

ChildOutcome ChildProcess::wait(std::optional<std::chrono::steady_clock::time_point> deadline) {
    bool timed_out = false;
    while (read_available()) {
        int wait_ms = -1;
        if (deadline) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                *deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) {
                timed_out = true;
                break;
            }
            wait_ms = static_cast<int>(std::min<long long>(left.count() + 1, 1 << 30));
        }
        pollfd p{fd_, POLLIN, 0};
        const int ready = ::poll(&p, 1, wait_ms);
        if (ready < 0 && errno != EINTR) break;
    }
    if (timed_out) kill_now();
    return finish(timed_out);
}

ChildOutcome ChildProcess::reap() { return finish(false); }

ChildOutcome ChildProcess::finish(bool timed_out) {
    ChildOutcome outcome;
    outcome.output = output_;
    if (pid_ <= 0) return outcome;
    int status = 0;
    pid_t done;
    do {
        done = ::waitpid(pid_, &status, 0);
    } while (done < 0 && errno == EINTR);
    pid_ = -1;
    close_pipe();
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
