// Discovers estimator plugins in folders: every *.so file is first scanned in a child process
// (plugin_scanner.hpp); only a library whose scan passed is ever loaded into this process.
// Refused files are kept with their reasons so that `estbench plugins` and `run` report them.
#pragma once

#include "plugin_host/plugin_library.hpp"
#include "plugin_host/plugin_scanner.hpp"

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

// The environment variable listing extra plugin folders, separated by ':'.
inline constexpr const char* kPluginPathVariable = "ESTBENCH_PLUGIN_PATH";

// A --plugin ID=PATH choice that cannot be honoured (the file is refused or has another id).
class PluginChoiceError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct CatalogOptions {
    ScanOptions scan;
    // --plugin ID=PATH: the library that provides ID, when several do (or from anywhere).
    std::map<std::string, std::filesystem::path> chosen;
};

class PluginCatalog {
public:
    // Scans, then loads, every plugin found in `folders`. Two libraries with one id are a
    // conflict: neither is loaded and both are named, unless options.chosen picks one. Missing
    // folders are skipped silently. Throws PluginChoiceError for an impossible choice.
    static PluginCatalog discover(const std::vector<std::filesystem::path>& folders,
                                  const CatalogOptions& options = {});

    const std::vector<std::shared_ptr<const PluginLibrary>>& plugins() const { return plugins_; }
    // Every file not loaded, with the reason (scan failures, conflicts, files not chosen).
    const std::vector<RefusedPlugin>& refused() const { return refused_; }
    // Ids given by several libraries and not resolved by a choice, with their files.
    const std::map<std::string, std::vector<std::filesystem::path>>& conflicts() const {
        return conflicts_;
    }

    // The plugin with this id, or nullptr.
    std::shared_ptr<const PluginLibrary> find(const std::string& id) const;

    // Why `id` is not available, as a sentence naming the files involved: "plugin id 'x' is
    // given by 2 libraries: A, B; ..." or "no plugin with id 'x' was found (found: ...)".
    std::string why_missing(const std::string& id) const;

    // "a, b, c": the ids found, for error messages.
    std::string id_list() const;

private:
    std::vector<std::shared_ptr<const PluginLibrary>> plugins_;
    std::vector<RefusedPlugin> refused_;
    std::map<std::string, std::vector<std::filesystem::path>> conflicts_;
};

// Parses "ID=PATH" (--plugin); throws PluginChoiceError naming the text when malformed.
std::pair<std::string, std::filesystem::path> parse_plugin_choice(const std::string& text);

// The folders searched by default, in order: `extra` (from the command line), then the
// folders in ESTBENCH_PLUGIN_PATH, then the plugin folder next to the executable
// (<exe>/../plugins in a build tree, <exe>/../<libdir>/estbench/plugins when installed).
std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& extra);

}  // namespace estbench
