#include "runner/host_facts.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <thread>
#include <vector>

#include <unistd.h>

#ifndef ESTBENCH_VERSION
#define ESTBENCH_VERSION "unknown"
#endif
#ifndef ESTBENCH_SOURCE_TREE
#define ESTBENCH_SOURCE_TREE ""
#endif
#ifndef ESTBENCH_CONFIGURED_COMMIT
#define ESTBENCH_CONFIGURED_COMMIT "unknown"
#endif
#ifndef ESTBENCH_BUILD_TYPE
#define ESTBENCH_BUILD_TYPE "unknown"
#endif

namespace estbench {

namespace {

// The first line a shell command prints, or "" (git missing, not a checkout, ...).
std::string first_line_of(const std::string& command) {
    std::FILE* pipe = ::popen((command + " 2>/dev/null").c_str(), "r");
    if (pipe == nullptr) return "";
    std::array<char, 512> buffer{};
    std::string line;
    if (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) line = buffer.data();
    // Drain so that the command is not killed by SIGPIPE before pclose.
    while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) {
    }
    const int status = ::pclose(pipe);
    if (status != 0) return "";
    while (!line.empty() && (line.back() == '\n' || line.back() == '\r')) line.pop_back();
    return line;
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("model name", 0) == 0) {
            const auto colon = line.find(':');
            if (colon != std::string::npos) {
                std::string model = line.substr(colon + 1);
                while (!model.empty() && model.front() == ' ') model.erase(model.begin());
                return model;
            }
        }
    }
    return "unknown";
}

std::string compiler_text() {
#if defined(__clang__)
    return std::string("Clang ") + __clang_version__;
#elif defined(__GNUC__)
    return "GCC " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
           std::to_string(__GNUC_PATCHLEVEL__);
#else
    return "unknown";
#endif
}

}  // namespace

BuildAndHost build_and_host() {
    BuildAndHost facts;
    facts.estbench_version = ESTBENCH_VERSION;
    const std::string tree = ESTBENCH_SOURCE_TREE;
    std::string commit;
    if (!tree.empty()) commit = first_line_of("git -C '" + tree + "' rev-parse HEAD");
    if (!commit.empty()) {
        facts.git_commit = commit;
        // Any tracked file changed since the commit: the numbers may not be the commit's.
        const std::string changed =
            first_line_of("git -C '" + tree + "' status --porcelain --untracked-files=no");
        facts.git_state = changed.empty() ? "clean" : "modified";
    } else {
        facts.git_commit = ESTBENCH_CONFIGURED_COMMIT;
        facts.git_state = "unknown";
    }
    facts.compiler = compiler_text();
    facts.build_type = ESTBENCH_BUILD_TYPE;
    char host[256] = {0};
    facts.host_name = ::gethostname(host, sizeof host - 1) == 0 ? host : "unknown";
    facts.host_cpu = cpu_model();
    facts.logical_cpus = std::thread::hardware_concurrency();
    return facts;
}

double steady_clock_overhead_ns() {
    constexpr int kPairs = 10001;
    std::vector<double> gaps(kPairs);
    for (double& gap : gaps) {
        const auto a = std::chrono::steady_clock::now();
        const auto b = std::chrono::steady_clock::now();
        gap = std::chrono::duration<double, std::nano>(b - a).count();
    }
    std::nth_element(gaps.begin(), gaps.begin() + kPairs / 2, gaps.end());
    return gaps[kPairs / 2];
}

std::string utc_now_iso8601() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    std::tm utc{};
    ::gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
    return text;
}

}  // namespace estbench
