#include "plugin_host/scan_cache.hpp"

#include "hashing/sha256.hpp"

#include <charconv>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace estbench {

namespace fs = std::filesystem;

namespace {

// Changes whenever the scanner's checks or this format change, so old results are rescanned.
std::string format_line() {
    return "estbench plugin scan 2, host ABI " + std::to_string(ESTBENCH_ABI_VERSION_MAJOR) + "." +
           std::to_string(ESTBENCH_ABI_VERSION_MINOR);
}

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\n' || c == '\t') c = ' ';
    return text;
}

fs::path entry_file(const fs::path& cache_dir, const LibraryFileKey& key) {
    return cache_dir / (sha256_hex(key.path.string()).substr(0, 32) + ".scan");
}

std::string key_text(const LibraryFileKey& key) {
    return format_line() + "\npath\t" + one_line(key.path.string()) + "\nsize\t" +
           std::to_string(key.size_bytes) + "\nmtime_ns\t" + std::to_string(key.mtime_ns) +
           "\nsha256\t" + key.sha256 + "\n";
}

}  // namespace

fs::path default_scan_cache_dir() {
    if (const char* dir = std::getenv(kScanCacheVariable)) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg != nullptr && *xdg != '\0')
        return fs::path(xdg) / "estbench" / "plugin-scans";
    if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
        return fs::path(home) / ".cache" / "estbench" / "plugin-scans";
    return {};
}

std::optional<LibraryFileKey> library_file_key(const fs::path& file) {
    std::error_code error;
    LibraryFileKey key;
    key.path = fs::absolute(file, error);
    if (error) return std::nullopt;
    key.size_bytes = fs::file_size(file, error);
    if (error) return std::nullopt;
    const auto mtime = fs::last_write_time(file, error);
    if (error) return std::nullopt;
    key.mtime_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(mtime.time_since_epoch()).count();
    try {
        key.sha256 = sha256_file_hex(file);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    return key;
}

std::optional<ScanResult> load_cached_scan(const fs::path& cache_dir, const LibraryFileKey& key,
                                           double timeout_s) {
    std::ifstream in(entry_file(cache_dir, key), std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream whole;
    whole << in.rdbuf();
    const std::string text = whole.str();
    const std::string expected_key = key_text(key);
    if (text.compare(0, expected_key.size(), expected_key) != 0) return std::nullopt;
    std::istringstream rest(text.substr(expected_key.size()));
    std::string passed_line, reason_line, timeout_line;
    if (!std::getline(rest, passed_line) || !std::getline(rest, reason_line) ||
        !std::getline(rest, timeout_line))
        return std::nullopt;
    ScanResult result;
    result.from_cache = true;
    result.sha256 = key.sha256;
    if (passed_line == "passed\t1") {
        std::ostringstream info_text;
        info_text << rest.rdbuf();
        auto info = parse_plugin_info_text(info_text.str());
        if (!info) return std::nullopt;
        result.passed = true;
        result.info = std::move(*info);
        result.info.sha256 = key.sha256;
        return result;
    }
    if (passed_line != "passed\t0" || reason_line.rfind("reason\t", 0) != 0) return std::nullopt;
    // A refusal by time limit holds only for a limit no longer than the one it was given.
    if (timeout_line == "timed_out_after_s\tnone") {
        // refused for another reason: holds whatever the limit
    } else if (timeout_line.rfind("timed_out_after_s\t", 0) == 0) {
        double limit = 0.0;
        const std::string value = timeout_line.substr(18);
        const auto parsed = std::from_chars(value.data(), value.data() + value.size(), limit);
        if (parsed.ec != std::errc() || timeout_s > limit) return std::nullopt;
    } else {
        return std::nullopt;
    }
    result.reason = reason_line.substr(7) + " (cached scan result)";
    return result;
}

void store_cached_scan(const fs::path& cache_dir, const LibraryFileKey& key, const ScanResult& result,
                       bool timed_out, double timeout_s) {
    std::error_code error;
    fs::create_directories(cache_dir, error);
    if (error) return;
    char limit[32];
    const auto end = std::to_chars(limit, limit + sizeof limit, timeout_s).ptr;
    std::string text = key_text(key) + "passed\t" + (result.passed ? "1" : "0") + "\nreason\t" +
                       one_line(result.reason) + "\ntimed_out_after_s\t" +
                       (timed_out ? std::string(limit, end) : std::string("none")) + "\n";
    if (result.passed) text += plugin_info_text(result.info);
    const fs::path target = entry_file(cache_dir, key);
    const fs::path temporary = target.string() + ".tmp-" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        out << text;
        if (!out) {
            fs::remove(temporary, error);
            return;
        }
    }
    fs::rename(temporary, target, error);
    if (error) fs::remove(temporary, error);
}

}  // namespace estbench
