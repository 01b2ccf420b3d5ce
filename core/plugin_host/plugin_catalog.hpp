// Discovers estimator plugins in folders: every *.so file is tried, and refused files are kept
// with their reasons so that `estbench plugins` can show them.
#pragma once

#include "plugin_host/plugin_library.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace estbench {

// The environment variable listing extra plugin folders, separated by ':'.
inline constexpr const char* kPluginPathVariable = "ESTBENCH_PLUGIN_PATH";

class PluginCatalog {
public:
    // Loads every plugin found in `folders`, in order. The first library with a given id wins;
    // a later one with the same id is refused. Missing folders are skipped silently.
    static PluginCatalog discover(const std::vector<std::filesystem::path>& folders);

    const std::vector<std::shared_ptr<const PluginLibrary>>& plugins() const { return plugins_; }
    const std::vector<RefusedPlugin>& refused() const { return refused_; }

    // The plugin with this id, or nullptr.
    std::shared_ptr<const PluginLibrary> find(const std::string& id) const;

    // "a, b, c": the ids found, for error messages.
    std::string id_list() const;

private:
    std::vector<std::shared_ptr<const PluginLibrary>> plugins_;
    std::vector<RefusedPlugin> refused_;
};

// The folders searched by default, in order: `extra` (from the command line), then the
// folders in ESTBENCH_PLUGIN_PATH, then the plugin folder next to the executable
// (<exe>/../plugins in a build tree, <exe>/../<libdir>/estbench/plugins when installed).
std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& extra);

}  // namespace estbench
