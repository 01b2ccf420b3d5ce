// Scans one plugin library in a short-lived child process, as audio hosts scan plugins: the
// child loads the library (running its load-time code), validates and describes its
// descriptor, unloads it (running its static destructors) and sends the description back.
// A library that crashes, hangs or exits at load or unload only ends the scanner process and
// is refused with the reason; the calling process never runs any of its code.
#pragma once

#include "plugin_host/plugin_library.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace estbench {

struct ScanOptions {
    double timeout_s = 10.0;  // wall-clock limit of one scanner process
    // Where scan results are cached (scan_cache.hpp); nullopt: default_scan_cache_dir();
    // an empty path: no cache.
    std::optional<std::filesystem::path> cache_dir;
};

struct ScanResult {
    bool passed = false;
    PluginInfo info;     // passed: the library's description (info.sha256 set)
    std::string reason;  // refused: why
    std::string sha256;  // of the file ("" when it could not be read)
    bool from_cache = false;
};

// Scans `file` (using and filling the cache). Never throws.
ScanResult scan_plugin(const std::filesystem::path& file, const ScanOptions& options = {});

// The scanner child's report, as text, and its parser (used by the scanner and the cache).
std::string plugin_info_text(const PluginInfo& info);
std::optional<PluginInfo> parse_plugin_info_text(const std::string& text);

}  // namespace estbench
