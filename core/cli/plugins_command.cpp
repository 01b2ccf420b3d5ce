// `estbench plugins`: lists every plugin found (with its library's SHA-256), and every file
// refused with the reason (on stdout, and as a warning on stderr). Each library is scanned in a
// child process first, so one that crashes, hangs or exits at load or unload is only refused.
#include "cli/commands.hpp"
#include "plugin_host/plugin_catalog.hpp"

#include <spdlog/spdlog.h>

#include <iostream>
#include <memory>
#include <sstream>
#include <string>

namespace estbench::cli {

namespace {

const char* kind_text(const PluginInfo& info) {
    if (info.is_log_estimator) return "non-causal whole-log estimator";
    return info.is_causal ? "causal" : "non-causal";
}

// ABI 1.1 tuning range: "  tune log [0.02, 2]", "  not tuned" for a fixed parameter of a
// plugin that declares ranges, nothing for a plugin that declares none.
std::string tuning_text(const PluginInfo& info, const ParameterInfo& p) {
    if (!info.declares_tuning) return {};
    const char* scale = nullptr;
    switch (p.tuning.scale) {
        case ESTBENCH_TUNING_LINEAR: scale = "linear"; break;
        case ESTBENCH_TUNING_LOG: scale = "log"; break;
        case ESTBENCH_TUNING_INTEGER: scale = "integer"; break;
        default: return "  not tuned";
    }
    std::ostringstream text;
    text << "  tune " << scale << " [" << p.tuning.low << ", " << p.tuning.high << "]";
    return text.str();
}

void print_plugin(const PluginInfo& info) {
    std::cout << info.id << "  " << info.version << "  (" << info.file.string() << ")\n"
              << "    " << info.description << "\n"
              << "    sha256 " << info.sha256 << "\n"
              << "    ABI " << info.abi_version_major << "." << info.abi_version_minor << ", "
              << kind_text(info) << ", "
              << (info.reports_variance ? "reports variances" : "no variances")
              << ", warm-up " << info.warmup_samples << " samples";
    if (info.warmup_s > 0.0) std::cout << " and " << info.warmup_s << " s";
    std::cout << "\n";
    if (info.parameters.empty()) std::cout << "    parameters: none\n";
    for (const auto& p : info.parameters) {
        std::cout << "    --set " << p.name << "=" << p.default_value;
        if (!p.unit.empty()) std::cout << " [" << p.unit << "]";
        std::cout << "  range [" << p.min_value << ", " << p.max_value << "]" << tuning_text(info, p)
                  << "  " << p.documentation << "\n";
    }
}

}  // namespace

void register_plugins_command(CLI::App& app, CommandAction& action) {
    auto options = std::make_shared<PluginFolderOption>();
    CLI::App* command = app.add_subcommand("plugins", "List the estimator plugins found");
    add_plugin_folder_option(*command, *options);
    command->callback([&action, options] {
        action = [options] {
            const auto folders = plugin_search_path(options->folders);
            const PluginCatalog catalog = PluginCatalog::discover(folders, catalog_options(*options));
            for (const auto& plugin : catalog.plugins()) print_plugin(plugin->info());
            if (catalog.plugins().empty()) {
                std::cout << "no plugins found; searched:";
                for (const auto& f : folders) std::cout << " " << f.string();
                std::cout << "\n";
            }
            for (const auto& refused : catalog.refused()) {
                std::cout << "refused  " << refused.file.string() << ": " << refused.reason << "\n";
                spdlog::warn("plugin file refused: {}: {}", refused.file.string(), refused.reason);
            }
            std::cout.flush();
            return 0;
        };
    });
}

}  // namespace estbench::cli
