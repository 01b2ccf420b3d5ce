#include "runner/temporary_files.hpp"

#include <cerrno>
#include <charconv>
#include <csignal>
#include <string>
#include <system_error>

#include <unistd.h>

namespace estbench {

namespace {

std::string this_host() {
    char name[256] = {};
    if (::gethostname(name, sizeof name - 1) != 0) return "";
    return name;
}

bool process_exists(pid_t pid) { return ::kill(pid, 0) == 0 || errno == EPERM; }

// True for a file whose writer is gone: ".<name>.tmp-<host>-<pid>-<n>" written on this host by
// a process that no longer exists. Other names (another host, an old format) are left alone.
bool writer_is_dead(const std::string& name, const std::string& host) {
    const auto tmp = name.rfind(".tmp-");
    if (tmp == std::string::npos) return false;
    const std::string tail = name.substr(tmp + 5);  // <host>-<pid>-<n>
    const auto last = tail.rfind('-');
    if (last == std::string::npos || last == 0) return false;
    const auto before = tail.rfind('-', last - 1);
    if (before == std::string::npos || tail.substr(0, before) != host) return false;
    pid_t pid = 0;
    auto [ptr, error] = std::from_chars(tail.data() + before + 1, tail.data() + last, pid);
    if (error != std::errc() || ptr != tail.data() + last || pid <= 0) return false;
    return !process_exists(pid);
}

}  // namespace

std::size_t remove_temporary_files(const std::filesystem::path& folder, TemporaryFileOwners owners) {
    std::size_t removed = 0;
    std::error_code error;
    const std::string host = this_host();
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        const std::string name = entry.path().filename().string();
        if (name.size() < 2 || name[0] != '.') continue;
        const bool temporary = name.find(".tmp-") != std::string::npos ||
                               (name.size() > 5 && name.compare(name.size() - 5, 5, ".copy") == 0);
        if (!temporary) continue;
        if (owners == TemporaryFileOwners::dead_on_this_host && !writer_is_dead(name, host)) continue;
        std::error_code ignored;
        if (std::filesystem::remove(entry.path(), ignored)) ++removed;
    }
    return removed;
}

}  // namespace estbench
