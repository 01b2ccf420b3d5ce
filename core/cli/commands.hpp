// Each subcommand registers itself on the application; its action returns the exit code.
#pragma once

#include "plugin_host/plugin_catalog.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <vector>

namespace estbench::cli {

// Options every command that loads plugins shares.
struct PluginFolderOption {
    std::vector<std::filesystem::path> folders;  // --plugin-dir, searched before the defaults
    std::vector<std::string> choices;            // --plugin ID=PATH
    double scan_timeout_s = 10.0;                // --scan-timeout
};

// Adds --plugin-dir, --plugin and --scan-timeout to a subcommand.
void add_plugin_folder_option(CLI::App& command, PluginFolderOption& option);

// The catalog options those give. Throws PluginChoiceError for a malformed --plugin.
CatalogOptions catalog_options(const PluginFolderOption& option);

// A subcommand's action; it returns the process exit code.
using CommandAction = std::function<int()>;

void register_plugins_command(CLI::App& app, CommandAction& action);
void register_simulate_command(CLI::App& app, CommandAction& action);
void register_measure_command(CLI::App& app, CommandAction& action);
void register_run_command(CLI::App& app, CommandAction& action);
void register_leaderboard_command(CLI::App& app, CommandAction& action);
void register_apply_command(CLI::App& app, CommandAction& action);
void register_tune_command(CLI::App& app, CommandAction& action);

}  // namespace estbench::cli
