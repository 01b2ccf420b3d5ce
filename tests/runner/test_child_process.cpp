// Worker processes: output through the pipe, exit statuses, signals, the time limit.
#include "runner/child_process.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace estbench {
namespace {

TEST(ChildProcess, PassesOutputAndExitStatus) {
    ChildProcess child = ChildProcess::start([](int fd) {
        write_all(fd, "done 3 ok\npartial");
        return 4;
    });
    const ChildOutcome outcome = child.wait(std::nullopt);
    EXPECT_EQ(outcome.kind, ChildOutcome::Kind::exited);
    EXPECT_EQ(outcome.exit_code, 4);
    EXPECT_EQ(outcome.output, "done 3 ok\npartial");
    EXPECT_FALSE(outcome.succeeded());
    EXPECT_EQ(outcome.describe(), "exited with status 4");
}

TEST(ChildProcess, ReportsTheSignalThatKilledIt) {
    ChildProcess child = ChildProcess::start([](int) -> int { std::abort(); });
    const ChildOutcome outcome = child.wait(std::nullopt);
    EXPECT_EQ(outcome.kind, ChildOutcome::Kind::signaled);
    EXPECT_EQ(outcome.signal, SIGABRT);
    EXPECT_EQ(outcome.describe(), "was killed by signal 6 (Aborted)");
}

TEST(ChildProcess, KillsAtTheDeadline) {
    ChildProcess child = ChildProcess::start([](int fd) {
        write_all(fd, "started\n");
        while (true) std::this_thread::sleep_for(std::chrono::milliseconds(10));
        return 0;
    });
    const auto start = std::chrono::steady_clock::now();
    const ChildOutcome outcome = child.wait(start + std::chrono::milliseconds(200));
    EXPECT_EQ(outcome.kind, ChildOutcome::Kind::timed_out);
    EXPECT_EQ(outcome.output, "started\n");
    EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(200));
}

TEST(ChildProcess, AnEscapingExceptionIsAFailureWithItsMessage) {
    ChildProcess child = ChildProcess::start([](int) -> int { throw std::runtime_error("boom"); });
    const ChildOutcome outcome = child.wait(std::nullopt);
    EXPECT_EQ(outcome.exit_code, 70);
    EXPECT_NE(outcome.output.find("child failed: boom"), std::string::npos);
}

TEST(ChildProcess, LinesArriveAsTheyAreWritten) {
    ChildProcess child = ChildProcess::start([](int fd) {
        write_all(fd, "a\nb\n");
        return 0;
    });
    std::vector<std::string> lines;
    while (child.read_available()) {
        for (auto& l : child.take_lines()) lines.push_back(l);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    for (auto& l : child.take_lines()) lines.push_back(l);
    EXPECT_EQ(lines, (std::vector<std::string>{"a", "b"}));
    EXPECT_TRUE(child.reap().succeeded());
}

}  // namespace
}  // namespace estbench
