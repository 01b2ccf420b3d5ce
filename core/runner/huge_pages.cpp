#include "runner/huge_pages.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

namespace estbench {

namespace {

// Huge pages for madvised memory; allocations up to 32 MiB from the heap (no per-allocation
// mmap), which grows 64 MiB at a time and is not trimmed below 256 MiB: a run's fresh buffers
// then lie in large huge-page ranges. With glibc's defaults (mmap from 128 KiB, the threshold
// rising as chunks are freed) they faulted in 4 KiB pages: in the speed matrix restricted to
// seed 1, 317,000 page faults and 2.1 s of system time; 139,000 and 1.2 s with these.
constexpr const char* kHeapTunables =
    "glibc.malloc.hugetlb=1:glibc.malloc.mmap_threshold=33554432:glibc.malloc.top_pad=67108864:"
    "glibc.malloc.trim_threshold=268435456";

}  // namespace

void reexec_with_huge_page_heap() {
    if (std::getenv("ESTBENCH_NO_HUGE_PAGES") != nullptr) return;
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    const std::string current = tunables != nullptr ? tunables : "";
    if (current.find("glibc.malloc.hugetlb") != std::string::npos) return;

    std::ifstream in("/proc/self/cmdline", std::ios::binary);
    const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<std::string> arguments;
    std::string argument;
    for (char c : raw) {
        if (c == '\0') {
            arguments.push_back(argument);
            argument.clear();
        } else {
            argument += c;
        }
    }
    if (arguments.empty()) return;
    std::vector<char*> argv;
    for (std::string& a : arguments) argv.push_back(a.data());
    argv.push_back(nullptr);

    const std::string value = current.empty() ? kHeapTunables : current + ":" + kHeapTunables;
    if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    ::execv("/proc/self/exe", argv.data());
    // execv failed: carry on with ordinary pages (and do not try again in children).
}

}  // namespace estbench
