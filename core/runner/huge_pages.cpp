#include "runner/huge_pages.hpp"

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <unistd.h>

namespace estbench {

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

    const std::string value = current.empty() ? "glibc.malloc.hugetlb=1" : current + ":glibc.malloc.hugetlb=1";
    if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
    ::execv("/proc/self/exe", argv.data());
    // execv failed: carry on with ordinary pages (and do not try again in children).
}

}  // namespace estbench
