// estbench: benchmark harness for joint velocity and acceleration estimators.
#include "cli/commands.hpp"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <exception>

namespace estbench::cli {

void add_plugin_folder_option(CLI::App& command, PluginFolderOption& option) {
    command.add_option("--plugin-dir", option.folders,
                       "Extra folder to search for estimator plugins (repeatable); searched "
                       "before ESTBENCH_PLUGIN_PATH and the built-in plugin folder");
    command.add_option("--plugin", option.choices,
                       "ID=PATH: use this library for plugin id ID (repeatable); required when "
                       "several libraries give the same id, which is otherwise an error");
    command.add_option("--scan-timeout", option.scan_timeout_s,
                       "Seconds each library's scanner process may take to load, describe and "
                       "unload it before it is refused (default 10)")
        ->check(CLI::PositiveNumber);
}

CatalogOptions catalog_options(const PluginFolderOption& option) {
    CatalogOptions options;
    options.scan.timeout_s = option.scan_timeout_s;
    for (const std::string& text : option.choices) {
        auto [id, path] = parse_plugin_choice(text);
        options.chosen[id] = std::filesystem::absolute(path);
    }
    return options;
}

}  // namespace estbench::cli

int main(int argc, char** argv) {
    CLI::App app{"estbench: benchmark harness for joint velocity and acceleration estimators"};
    app.set_version_flag("--version", std::string("estbench ") + ESTBENCH_VERSION);
    app.require_subcommand(1);
    bool verbose = false;
    app.add_flag("-v,--verbose", verbose, "Log debug messages");

    estbench::cli::CommandAction action;
    estbench::cli::register_plugins_command(app, action);
    estbench::cli::register_simulate_command(app, action);
    estbench::cli::register_measure_command(app, action);
    estbench::cli::register_run_command(app, action);
    estbench::cli::register_leaderboard_command(app, action);
    estbench::cli::register_apply_command(app, action);
    estbench::cli::register_tune_command(app, action);

    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    // Logs and errors go to stderr, so stdout carries only a command's own output.
    spdlog::set_default_logger(spdlog::stderr_color_mt("estbench"));
    spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::info);
    spdlog::set_pattern("[%l] %v");
    try {
        return action ? action() : 1;
    } catch (const std::exception& e) {
        spdlog::error("{}", e.what());
        return 1;
    }
}
