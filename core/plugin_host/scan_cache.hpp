// Scan results on disk, one small file per library path, valid while the library's path, size,
// modification time and SHA-256 are unchanged (and the host's scanner format is the same), so
// that a library that hangs at load costs its time limit once, not on every command.
#pragma once

#include "plugin_host/plugin_scanner.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace estbench {

// The environment variable naming the cache folder (overrides the default).
inline constexpr const char* kScanCacheVariable = "ESTBENCH_SCAN_CACHE";

// $ESTBENCH_SCAN_CACHE, else $XDG_CACHE_HOME/estbench/plugin-scans, else
// $HOME/.cache/estbench/plugin-scans; empty when none is set.
std::filesystem::path default_scan_cache_dir();

// What identifies a library file's content for the cache.
struct LibraryFileKey {
    std::filesystem::path path;  // absolute
    std::uintmax_t size_bytes = 0;
    std::int64_t mtime_ns = 0;
    std::string sha256;
};

// The key of `file`, or nullopt when it cannot be read.
std::optional<LibraryFileKey> library_file_key(const std::filesystem::path& file);

// A cached result for exactly this key, or nullopt. A refusal for a scan that timed out is
// only reused when it had at least `timeout_s`. Never throws.
std::optional<ScanResult> load_cached_scan(const std::filesystem::path& cache_dir,
                                           const LibraryFileKey& key, double timeout_s);

// Stores a result (atomically: a temporary file renamed). Failures are ignored: the cache is
// an optimisation.
void store_cached_scan(const std::filesystem::path& cache_dir, const LibraryFileKey& key,
                       const ScanResult& result, bool timed_out, double timeout_s);

}  // namespace estbench
