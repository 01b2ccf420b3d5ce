// One loaded plugin library and the validated description of its estimator.
#pragma once

#include <estbench/estimator_abi.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace estbench {

// ABI 1.1: how a tuner may search a parameter; FIXED (not tuned) when the plugin declares none.
struct TuningRange {
    estbench_tuning_scale scale = ESTBENCH_TUNING_FIXED;
    double low = 0.0;   // inside [min_value, max_value]; > 0 for LOG
    double high = 0.0;
};

struct ParameterInfo {
    std::string name;
    std::string unit;
    double default_value = 0.0;
    double min_value = 0.0;
    double max_value = 0.0;
    std::string documentation;
    TuningRange tuning{};
};

// The host's own copy of a plugin's descriptor, plus where it came from.
struct PluginInfo {
    std::string id;
    std::string version;
    std::string description;
    bool is_causal = true;
    bool reports_variance = false;
    std::uint32_t warmup_samples = 0;
    std::vector<ParameterInfo> parameters;
    // ABI 1.1 (their 1.0 meaning when the descriptor's struct_size does not cover them):
    double warmup_s = 0.0;          // estimates before first time + warmup_s are not scored
    bool declares_tuning = false;   // the descriptor gave tuning ranges (ParameterInfo::tuning)
    bool is_log_estimator = false;  // estimate_log on the whole log instead of update
    std::uint32_t abi_version_major = 0;
    std::uint32_t abi_version_minor = 0;
    std::filesystem::path file;
    std::string sha256;  // of the library file, hex; set by the catalog from its scan
};

class PluginLibrary;

// A file the loader would not accept, and why.
struct RefusedPlugin {
    std::filesystem::path file;
    std::string reason;
};

// Opens a shared library and validates its descriptor. The library stays loaded as long as
// any shared_ptr to it lives; every estimator instance holds one.
class PluginLibrary {
public:
    // Returns the library or the reason the file was refused. Never throws. This runs the
    // library's load-time code in the calling process: outside the scanner (plugin_scanner),
    // call it only for a file whose scan passed.
    // `sha256` (the file's, from its scan) is copied into info().
    static std::variant<std::shared_ptr<const PluginLibrary>, RefusedPlugin> open(
        const std::filesystem::path& file, const std::string& sha256 = {});

    ~PluginLibrary();
    PluginLibrary(const PluginLibrary&) = delete;
    PluginLibrary& operator=(const PluginLibrary&) = delete;

    const PluginInfo& info() const { return info_; }
    const estbench_descriptor& descriptor() const { return *descriptor_; }

private:
    struct Handle;
    PluginLibrary(std::unique_ptr<Handle> handle, const estbench_descriptor* descriptor,
                  PluginInfo info);

    std::unique_ptr<Handle> handle_;
    const estbench_descriptor* descriptor_;
    PluginInfo info_;
};

}  // namespace estbench
