// `estbench tune MATRIX -o DIR`: tunes every estimator of the matrix's tuning section at every
// (rate, sensor) on the training seeds and scores the choices on the held-out seeds (protocol:
// docs/tuning.md). Truth is simulated once per scenario (the run's truth cache, shared with
// `estbench run` on the same folder); each job (estimator x rate x sensor) runs in a worker
// process of its own, so a plugin that crashes or hangs costs one evaluation (scored as failed,
// the worker restarted with the measurements so far replayed), never the tuning.
// Writes DIR/tuned_leaderboard.csv, DIR/robustness.csv, DIR/tuning/history.csv and
// DIR/tuning/runs/<id>.csv (the held-out runs, runs.csv's columns).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

struct TuneOptions {
    std::filesystem::path matrix_file;
    std::filesystem::path output_dir;  // empty: results/<matrix name>
    std::size_t jobs = 0;              // worker processes; 0: the number of logical CPUs
    std::vector<std::filesystem::path> plugin_folders;
    std::filesystem::path cache_dir;   // truth cache; empty: <output_dir>/cache
};

struct TuneSummary {
    std::filesystem::path output_dir;
    std::size_t jobs = 0;             // estimator x rate x sensor
    std::size_t jobs_failed = 0;      // without a result (plugin not found, worker kept dying)
    std::size_t measurements = 0;     // training measurements (point x scenario) made
    std::size_t failed_measurements = 0;
    std::size_t held_out_runs = 0;
    std::size_t restarts = 0;         // workers that died and were restarted
    std::size_t choices_at_bound = 0; // searched choices at an end of their range (at_bound column)
    double truth_wall_time_s = 0.0;
    double wall_time_s = 0.0;
};

// Throws MatrixError for a bad matrix or tuning section, RunnerError for a folder another
// process holds, ReportWriteError when an output cannot be written. Failing plugins never throw.
TuneSummary run_tuning(const TuneOptions& options);

}  // namespace estbench
