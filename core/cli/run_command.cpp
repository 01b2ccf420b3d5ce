// `estbench run MATRIX.yaml`: runs a scenario matrix (or one shard of it) into a run folder.
#include "cli/command_line_text.hpp"
#include "cli/commands.hpp"
#include "matrix/shard.hpp"
#include "runner/huge_pages.hpp"
#include "runner/matrix_runner.hpp"

#include <spdlog/spdlog.h>

#include <memory>
#include <string>

#include <unistd.h>

namespace estbench::cli {

namespace {

// Exit statuses of `estbench run` (docs/running-a-matrix.md, "What is promised").
constexpr int kSomeRunsFailedExitStatus = 2;  // finished; some runs' status is not ok
constexpr int kHostFailureExitStatus = 4;     // stopped by a host failure; --resume finishes it
constexpr int kSignalExitStatusBase = 128;    // + the signal: stopped by SIGINT (130), SIGTERM (143)

struct RunCommandOptions {
    std::string matrix_file;
    std::string output_dir;
    std::size_t jobs = 0;
    std::string shard = "1/1";
    bool resume = false;
    bool retry_failed = false;
    bool truth_only = false;
    std::string cache_dir;
    double memory_limit_mib = 0.0;  // 0: the matrix's limits.memory_mib
    double cpu_time_limit_s = 0.0;  // 0: the matrix's limits.cpu_time_s
    PluginFolderOption plugins;
};

}  // namespace

void register_run_command(CLI::App& app, CommandAction& action) {
    auto options = std::make_shared<RunCommandOptions>();
    CLI::App* command = app.add_subcommand(
        "run", "Run a scenario matrix: every estimator configuration on every scenario x rate x "
               "sensor x seed, scored against the simulated truth");
    command->add_option("matrix", options->matrix_file, "The matrix file (YAML)")
        ->required()
        ->check(CLI::ExistingFile);
    command->add_option("-o,--output", options->output_dir,
                        "Run folder (default: results/<matrix name>)");
    command->add_option("-j,--jobs", options->jobs,
                        "Worker processes in parallel (default: the number of logical CPUs)")
        ->check(CLI::PositiveNumber);
    command->add_option("--shard", options->shard,
                        "Run only shard I of N (I/N): the cells whose index % N == I - 1");
    command->add_flag("--resume", options->resume,
                      "Finish a run folder that already holds a run: runs with a result are kept");
    command->add_flag("--retry-failed", options->retry_failed,
                      "With --resume: run again the runs recorded as crashed or timeout (e.g. "
                      "after a machine was overloaded); other statuses are results and are kept");
    command->add_option("--cache-dir", options->cache_dir,
                        "Folder of the truth cache (default: <run folder>/cache); may be shared "
                        "by several run folders");
    command->add_flag("--truth-only", options->truth_only,
                      "Only simulate and cache the truth of the (shard's) scenarios, then stop: "
                      "warms a shared --cache-dir before the shards of a cluster run start");
    command->add_option("--memory-limit", options->memory_limit_mib,
                        "Address-space limit of each run's worker process, MiB (overrides the "
                        "matrix's limits.memory_mib; default 8192)")
        ->check(CLI::PositiveNumber);
    command->add_option("--cpu-limit", options->cpu_time_limit_s,
                        "CPU-time limit of each run's worker process, s (overrides the matrix's "
                        "limits.cpu_time_s; default: none)")
        ->check(CLI::PositiveNumber);
    add_plugin_folder_option(*command, options->plugins);
    command->callback([&action, options] {
        action = [options] {
            reexec_with_huge_page_heap();  // once, before anything is written; see huge_pages.hpp
            MatrixRunOptions run;
            run.matrix_file = options->matrix_file;
            run.output_dir = options->output_dir;
            run.jobs = options->jobs;
            run.shard = parse_shard(options->shard);
            run.resume = options->resume;
            if (options->retry_failed && !options->resume) {
                spdlog::error("estbench run: --retry-failed retries the failed runs of an existing "
                              "run folder; give it with --resume");
                return 1;
            }
            run.retry_failed = options->retry_failed;
            run.plugin_folders = options->plugins.folders;
            run.catalog = catalog_options(options->plugins);
            if (options->memory_limit_mib > 0.0) run.memory_limit_mib = options->memory_limit_mib;
            if (options->cpu_time_limit_s > 0.0) run.cpu_time_limit_s = options->cpu_time_limit_s;
            run.cache_dir = options->cache_dir;
            run.command_line = command_line_text();
            run.progress_bar = ::isatty(STDERR_FILENO) == 1;
            run.truth_only = options->truth_only;
            MatrixRunSummary summary;
            try {
                summary = run_matrix(run);
            } catch (const HostError& e) {
                spdlog::error("{}", e.what());
                return kHostFailureExitStatus;
            } catch (const RunInterrupted& e) {
                spdlog::error("{}", e.what());
                return kSignalExitStatusBase + e.signal;
            }
            if (run.truth_only) {
                spdlog::info("truth cached in {:.1f} s", summary.wall_time_s);
                return 0;
            }
            std::string statuses;
            std::size_t failed = summary.aggregation.missing();
            for (const auto& [status, n] : summary.aggregation.by_status) {
                statuses += (statuses.empty() ? "" : ", ") + std::to_string(n) + " " + status;
                if (status != "ok") failed += n;
            }
            spdlog::info("{} runs ({}) in {:.1f} s; results in {}", summary.aggregation.found,
                         statuses.empty() ? "none" : statuses, summary.wall_time_s,
                         summary.output_dir.string());
            if (failed > 0) {
                spdlog::warn("{} of the {} runs did not end ok (their status and message are in "
                             "runs.csv); exit status {}", failed, summary.aggregation.expected,
                             kSomeRunsFailedExitStatus);
                return kSomeRunsFailedExitStatus;
            }
            return 0;
        };
    });
}

}  // namespace estbench::cli
