// `estbench run`: executes a matrix (or one shard of it) into a run folder. Truth is simulated
// once per scenario (cached by content hash), each cell's log is measured once in the cell's
// worker process, and every estimator run executes in a process of its own, so that a plugin
// that crashes, hangs, throws or returns NaN is a status in the results and every other run
// still completes. Results are written as they complete; --resume finishes an interrupted run.
#pragma once

#include "matrix/shard.hpp"
#include "plugin_host/plugin_catalog.hpp"
#include "runner/aggregation.hpp"
#include "runner/host_failure.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

// A run that cannot start (e.g. the folder already holds a run and --resume was not given).
class RunnerError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct MatrixRunOptions {
    std::filesystem::path matrix_file;
    std::filesystem::path output_dir;  // empty: results/<matrix name>
    std::size_t jobs = 0;              // parallel worker processes; 0: the number of logical CPUs
    Shard shard;                       // 1/1: the whole matrix
    bool resume = false;               // finish a run folder that already holds a run
    bool retry_failed = false;         // with resume: run crashed and timed-out runs again
    std::vector<std::filesystem::path> plugin_folders;  // searched first
    CatalogOptions catalog;            // scan limit and --plugin ID=PATH choices
    // Override the matrix's limits.memory_mib and limits.cpu_time_s (--memory-limit, --cpu-limit).
    std::optional<double> memory_limit_mib;
    std::optional<double> cpu_time_limit_s;
    std::filesystem::path cache_dir;   // truth cache; empty: <output_dir>/cache
    std::string command_line;          // for provenance.json
    bool progress_bar = false;         // draw a bar (stderr is a terminal) instead of log lines
    // Only simulate (and cache) the truth of the shard's scenarios, then stop: warms a shared
    // --cache-dir before the shards of a cluster run start. Writes nothing into output_dir.
    bool truth_only = false;
};

struct MatrixRunSummary {
    std::filesystem::path output_dir;
    std::size_t runs_in_shard = 0;
    std::size_t runs_already_done = 0;  // found on disk (resume)
    std::size_t runs_damaged = 0;       // result files found damaged (resume), run again
    std::size_t runs_executed = 0;
    AggregationSummary aggregation;
    double wall_time_s = 0.0;
};

// Throws MatrixError for a bad matrix or scenario, RunnerError for a folder it may not use,
// HostError when the host fails (the folder or the cache cannot be written, a worker cannot
// be created: the run stops there, and --resume finishes it), RunInterrupted at SIGINT or
// SIGTERM (its what() says where it stopped and how to resume). Failing runs never throw.
MatrixRunSummary run_matrix(const MatrixRunOptions& options);

}  // namespace estbench
