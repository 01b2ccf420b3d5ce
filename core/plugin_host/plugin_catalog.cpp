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

PluginCatalog PluginCatalog::discover(const std::vector<std::filesystem::path>& folders,
                                     const CatalogOptions& options) {
    PluginCatalog catalog;
    // Every distinct file: the folders' files, then the chosen ones.
    std::vector<std::filesystem::path> files, seen;
    auto add = [&](const std::filesystem::path& file) {
        std::error_code error;
        auto canonical = std::filesystem::weakly_canonical(file, error);
        if (std::find(seen.begin(), seen.end(), canonical) != seen.end()) return;
        seen.push_back(canonical);
        files.push_back(file);
    };
    for (const auto& folder : folders)
        for (const auto& file : library_files_in(folder)) add(file);
    for (const auto& [id, file] : options.chosen) add(file);

    std::vector<ScanResult> passed;
    for (const auto& file : files) {
        ScanResult scan = scan_plugin(file, options.scan);
        if (!scan.passed)
            catalog.refused_.push_back({file, scan.reason});
        else
            passed.push_back(std::move(scan));
    }
    auto same_file = [](const std::filesystem::path& a, const std::filesystem::path& b) {
        std::error_code error;
        return std::filesystem::weakly_canonical(a, error) == std::filesystem::weakly_canonical(b, error);
    };
    for (const auto& [id, file] : options.chosen) {
        const auto it = std::find_if(passed.begin(), passed.end(),
                                     [&](const ScanResult& s) { return same_file(s.info.file, file); });
        if (it == passed.end()) {
            std::string reason = "not found";
            for (const auto& refused : catalog.refused_)
                if (same_file(refused.file, file)) reason = "refused: " + refused.reason;
            throw PluginChoiceError("--plugin " + id + "=" + file.string() + ": the library is " + reason);
        }
        if (it->info.id != id)
            throw PluginChoiceError("--plugin " + id + "=" + file.string() + ": that library's id is '" +
                                    it->info.id + "', not '" + id + "'");
    }

    // Which library provides each id.
    std::map<std::string, std::vector<const ScanResult*>> by_id;
    for (const ScanResult& scan : passed) by_id[scan.info.id].push_back(&scan);
    for (const auto& [id, scans] : by_id) {
        const ScanResult* use = scans.front();
        if (const auto choice = options.chosen.find(id); choice != options.chosen.end()) {
            for (const ScanResult* scan : scans)
                if (same_file(scan->info.file, choice->second)) use = scan;
            for (const ScanResult* scan : scans)
                if (scan != use)
                    catalog.refused_.push_back({scan->info.file, "not used: its id '" + id +
                                                                     "' is chosen from " +
                                                                     use->info.file.string() +
                                                                     " by --plugin " + id + "=PATH"});
        } else if (scans.size() > 1) {
            std::string names;
            for (const ScanResult* scan : scans) {
                catalog.conflicts_[id].push_back(scan->info.file);
                names += (names.empty() ? "" : ", ") + scan->info.file.string();
            }
            for (const ScanResult* scan : scans)
                catalog.refused_.push_back({scan->info.file, "duplicate id '" + id + "': " +
                                                                 std::to_string(scans.size()) +
                                                                 " libraries give it (" + names +
                                                                 "); pick one with --plugin " + id +
                                                                 "=PATH"});
            continue;
        }
        // The scan passed: only now does this process load the library.
        auto opened = PluginLibrary::open(use->info.file, use->sha256);
        if (auto* refused = std::get_if<RefusedPlugin>(&opened)) {
            catalog.refused_.push_back(std::move(*refused));
            continue;
        }
        catalog.plugins_.push_back(std::get<std::shared_ptr<const PluginLibrary>>(std::move(opened)));
    }
    // A stable order: the order in which the files were found.
    auto position = [&](const std::filesystem::path& file) {
        return std::find(files.begin(), files.end(), file) - files.begin();
    };
    std::stable_sort(catalog.plugins_.begin(), catalog.plugins_.end(), [&](const auto& a, const auto& b) {
        return position(a->info().file) < position(b->info().file);
    });
    std::stable_sort(catalog.refused_.begin(), catalog.refused_.end(),
                     [&](const auto& a, const auto& b) { return position(a.file) < position(b.file); });
    return catalog;
}

std::shared_ptr<const PluginLibrary> PluginCatalog::find(const std::string& id) const {
    for (const auto& plugin : plugins_)
        if (plugin->info().id == id) return plugin;
    return nullptr;
}

std::string PluginCatalog::why_missing(const std::string& id) const {
    if (const auto conflict = conflicts_.find(id); conflict != conflicts_.end()) {
        std::string names;
        for (const auto& file : conflict->second) names += (names.empty() ? "" : ", ") + file.string();
        return "plugin id '" + id + "' is given by " + std::to_string(conflict->second.size()) +
               " libraries: " + names + "; pick one with --plugin " + id + "=PATH (or remove the others)";
    }
    std::string message = "no plugin with id '" + id + "' was found (found: " + id_list() + ")";
    for (const auto& refused : refused_)
        if (refused.file.stem() == id)
            message += "; " + refused.file.string() + " was refused: " + refused.reason;
    return message;
}

std::pair<std::string, std::filesystem::path> parse_plugin_choice(const std::string& text) {
    const auto equals = text.find('=');
    if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
        throw PluginChoiceError("--plugin " + text + ": expected ID=PATH (a plugin id and its library file)");
    return {text.substr(0, equals), std::filesystem::path(text.substr(equals + 1))};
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
