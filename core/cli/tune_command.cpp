// `estbench tune MATRIX.yaml`: tunes every estimator of the matrix at every (rate, sensor) on
// training seeds and scores the choices on held-out seeds and left-out scenarios
// (docs/tuning.md).
#include "cli/commands.hpp"
#include "runner/huge_pages.hpp"
#include "tuning/tuning_runner.hpp"

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

namespace estbench::cli {

namespace {

struct TuneCommandOptions {
    std::string matrix_file;
    std::string output_dir;
    std::size_t jobs = 0;
    std::string cache_dir;
    PluginFolderOption plugins;
};

}  // namespace

void register_tune_command(CLI::App& app, CommandAction& action) {
    auto options = std::make_shared<TuneCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "tune", "Tune every estimator of a matrix (its `tuning:` section) per rate and sensor on "
                "training seeds; score the choices on held-out seeds and left-out scenarios");
    command->add_option("matrix", options->matrix_file, "The matrix file (YAML)")
        ->required()
        ->check(CLI::ExistingFile);
    command->add_option("-o,--output", options->output_dir,
                        "Run folder (default: results/<matrix name>); may hold an `estbench run` of "
                        "the same matrix, whose truth cache it shares");
    command->add_option("-j,--jobs", options->jobs,
                        "Worker processes in parallel (default: the number of logical CPUs)")
        ->check(CLI::PositiveNumber);
    command->add_option("--cache-dir", options->cache_dir,
                        "Folder of the truth cache (default: <run folder>/cache)");
    add_plugin_folder_option(*command, options->plugins);
    command->callback([&action, options] {
        action = [options] {
            reexec_with_huge_page_heap();  // as `estbench run`: see huge_pages.hpp
            TuneOptions tune;
            tune.matrix_file = options->matrix_file;
            tune.output_dir = options->output_dir;
            tune.jobs = options->jobs;
            tune.cache_dir = options->cache_dir;
            tune.plugin_folders = options->plugins.folders;
            const TuneSummary s = run_tuning(tune);
            spdlog::info("{} tuning jobs ({} failed), {} training measurements ({} failed), {} held-out "
                         "runs, {} worker restarts; truth {:.1f} s, total {:.1f} s; results in {}",
                         s.jobs, s.jobs_failed, s.measurements, s.failed_measurements, s.held_out_runs,
                         s.restarts, s.truth_wall_time_s, s.wall_time_s, s.output_dir.string());
            if (s.choices_at_bound > 0)
                spdlog::warn("{} tuned choices sit at an end of their search range (the "
                             "at_bound column of tuned_leaderboard.csv says which and why)",
                             s.choices_at_bound);
            return 0;
        };
    });
}

}  // namespace estbench::cli
