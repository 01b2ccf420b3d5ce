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

struct ParameterInfo {
    std::string name;
    std::string unit;
    double default_value = 0.0;
    double min_value = 0.0;
    double max_value = 0.0;
    std::string documentation;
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
