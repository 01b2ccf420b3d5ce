// Worker processes: output through the pipe, exit statuses, signals, the time limit, the end
// of a child being its exit (not its pipe's end), its process group killed with it, and the
// memory and CPU limits.
#include "runner/child_process.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <unistd.h>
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

TEST(ChildProcess, IsDoneWhenItExitsEvenIfAProcessItForkedHoldsThePipe) {
    int grandchild_pipe[2];
    ASSERT_EQ(::pipe(grandchild_pipe), 0);
    ChildProcess child = ChildProcess::start([&](int fd) {
        const pid_t grandchild = ::fork();
        if (grandchild == 0) {  // holds the child's pipe open for an hour
            ::sleep(3600);
            ::_exit(0);
        }
        write_all(grandchild_pipe[1], std::to_string(grandchild) + "\n");
        write_all(fd, "result\n");
        return 0;
    });
    ::close(grandchild_pipe[1]);
    const auto start = std::chrono::steady_clock::now();
    const ChildOutcome outcome = child.wait(start + std::chrono::seconds(20));
    EXPECT_EQ(outcome.kind, ChildOutcome::Kind::exited);
    EXPECT_TRUE(outcome.succeeded());
    EXPECT_EQ(outcome.output, "result\n");
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(15));
    char text[32] = {};
    ASSERT_GT(::read(grandchild_pipe[0], text, sizeof text - 1), 0);
    ::close(grandchild_pipe[0]);
    const pid_t grandchild = std::atoi(text);
    // Killed with the child's process group (it is not our child: poll until it is gone).
    bool gone = false;
    for (int i = 0; i < 200 && !gone; ++i) {
        gone = ::kill(grandchild, 0) != 0;
        if (!gone) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    EXPECT_TRUE(gone) << "the forked process " << grandchild << " outlived the child";
}

TEST(ChildProcess, RunawayAllocationStopsAtTheMemoryLimitAndIsRecognised) {
    ChildLimits limits;
    limits.memory_bytes = std::uint64_t{512} << 20;
    ChildProcess child = ChildProcess::start(
        [](int) {
            std::vector<char*> blocks;
            while (true) {
                char* block = static_cast<char*>(std::malloc(std::size_t{8} << 20));
                if (block == nullptr) return 3;  // what a careful plugin does: report it
                std::memset(block, 1, std::size_t{8} << 20);
                blocks.push_back(block);
            }
        },
        {}, limits);
    const ChildOutcome outcome = child.wait(std::chrono::steady_clock::now() + std::chrono::seconds(60));
    EXPECT_EQ(outcome.exit_code, 3);
    EXPECT_LE(outcome.max_resident_bytes, *limits.memory_bytes);
    EXPECT_TRUE(outcome.reached_memory_limit(limits)) << outcome.max_resident_bytes;
    // A child that fails without growing is not called out of memory.
    ChildProcess small = ChildProcess::start([](int) { return 3; }, {}, limits);
    EXPECT_FALSE(small.wait(std::nullopt).reached_memory_limit(limits));
}

TEST(ChildProcess, ACpuBoundChildStopsAtItsCpuLimit) {
    ChildLimits limits;
    limits.cpu_time_s = 1.0;
    ChildProcess child = ChildProcess::start(
        [](int) {
            volatile unsigned long spin = 0;
            while (true) spin = spin + 1;
            return 0;
        },
        {}, limits);
    const ChildOutcome outcome = child.wait(std::chrono::steady_clock::now() + std::chrono::seconds(60));
    EXPECT_EQ(outcome.kind, ChildOutcome::Kind::signaled);
    EXPECT_TRUE(outcome.exceeded_cpu_time(limits)) << outcome.describe() << ", " << outcome.cpu_time_s;
    // Not stopped long before its limit. The kernel checks RLIMIT_CPU on scheduler ticks and
    // rusage rounds differently, so under a heavy load the figure read back was 0.87 s.
    EXPECT_GE(outcome.cpu_time_s, 0.5);
}

}  // namespace
}  // namespace estbench
