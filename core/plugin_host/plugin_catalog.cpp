#include "plugin_host/plugin_catalog.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>
#include <system_error>

#include <boost/dll/runtime_symbol_info.hpp>

namespace estbench {

namespace {

std::vector<std::filesystem::path> library_files_in(const std::filesystem::path& folder) {
    std::vector<std::filesystem::path> files;
    std::error_code error;
    if (!std::filesystem::is_directory(folder, error)) return files;
    for (const auto& entry : std::filesystem::directory_iterator(folder, error)) {
        if (entry.is_regular_file(error) && entry.path().extension() == ".so")
            files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());  // a stable, reproducible order
    return files;
}

}  // namespace

PluginCatalog PluginCatalog::discover(const std::vector<std::filesystem::path>& folders) {
    PluginCatalog catalog;
    std::vector<std::filesystem::path> seen;
    for (const auto& folder : folders) {
        for (const auto& file : library_files_in(folder)) {
            std::error_code error;
            auto canonical = std::filesystem::weakly_canonical(file, error);
            if (std::find(seen.begin(), seen.end(), canonical) != seen.end()) continue;
            seen.push_back(canonical);
            auto opened = PluginLibrary::open(file);
            if (auto* refused = std::get_if<RefusedPlugin>(&opened)) {
                catalog.refused_.push_back(std::move(*refused));
                continue;
            }
            auto library = std::get<std::shared_ptr<const PluginLibrary>>(std::move(opened));
            if (auto existing = catalog.find(library->info().id)) {
                catalog.refused_.push_back(
                    {file, "duplicate id '" + library->info().id + "': already loaded from " +
                               existing->info().file.string()});
                continue;
            }
            catalog.plugins_.push_back(std::move(library));
        }
    }
    return catalog;
}

std::shared_ptr<const PluginLibrary> PluginCatalog::find(const std::string& id) const {
    for (const auto& plugin : plugins_)
        if (plugin->info().id == id) return plugin;
    return nullptr;
}

std::string PluginCatalog::id_list() const {
    std::string list;
    for (const auto& plugin : plugins_) {
        if (!list.empty()) list += ", ";
        list += plugin->info().id;
    }
    return list.empty() ? "(none)" : list;
}

std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& extra) {
    std::vector<std::filesystem::path> folders(extra.begin(), extra.end());
    if (const char* variable = std::getenv(kPluginPathVariable)) {
        std::stringstream stream(variable);
        std::string folder;
        while (std::getline(stream, folder, ':'))
            if (!folder.empty()) folders.emplace_back(folder);
    }
    const std::filesystem::path exe_dir = boost::dll::program_location().parent_path().string();
    folders.push_back(exe_dir.parent_path() / "plugins");
    // Installed: <prefix>/bin/estbench and <prefix>/<libdir>/estbench/plugins, where libdir is
    // what GNUInstallDirs chose at configure time (e.g. lib, or lib/x86_64-linux-gnu for /usr).
    folders.push_back(exe_dir.parent_path() / ESTBENCH_INSTALL_PLUGIN_DIR);
    return folders;
}

}  // namespace estbench
