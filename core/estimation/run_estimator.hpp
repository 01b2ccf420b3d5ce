// Feeds a whole position log through one estimator instance, sample by sample (or, for an
// ABI 1.1 log estimator, in one estimate_log call), and collects its estimates. A plugin that fails or writes a non-finite value does not abort the caller:
// the run stops there and says so in EstimationRun::failure, keeping the estimates before it.
#pragma once

#include "plugin_host/estimator_instance.hpp"
#include "series/kinematic_series.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace estbench {

enum class RunFailureKind {
    plugin_error,    // the plugin's update returned an error (e.g. an exception it threw)
    invalid_output,  // an estimate was NaN or infinite, or a variance was negative
};

struct RunFailure {
    RunFailureKind kind = RunFailureKind::plugin_error;
    std::size_t sample_index = 0;  // 0-based index into the log
    double time_s = 0.0;
    // invalid_output only: which joint and quantity ("position", "velocity", "acceleration",
    // "position_variance", "velocity_variance", "acceleration_variance"), and the value.
    std::optional<std::size_t> joint;
    std::string quantity;
    double value = 0.0;
    std::string message;  // one complete sentence for a user or a results table
};

struct RunOptions {
    // Time every update() call (steady_clock, ns) into EstimationRun::update_time_ns; for a log
    // estimator, its one estimate_log call.
    bool measure_update_time = false;
    // Keep the estimated positions (and their variances). The scoring reads velocities and
    // accelerations only: a matrix run that keeps no estimates for plots skips them, a third
    // less memory written per run (which costs page faults and cache misses at 10 kHz). The
    // positions are checked like every other output either way.
    bool keep_positions = true;
};

struct EstimationRun {
    // One row per sample the estimator answered validly: all of them when failure is empty,
    // the samples before the failing one otherwise. Variances only if the plugin reports them;
    // position_rad and position_variance empty unless RunOptions::keep_positions.
    KinematicSeries estimates;
    // CPU time of each timed update() call, in ns, when RunOptions::measure_update_time.
    // A log estimator makes no update calls: its one entry is the estimate_log call's time
    // divided by the sample count (rounded), so that per-update summaries give
    // ns per joint-sample = call time / (samples * joints), as for a sample-by-sample one.
    std::vector<std::int64_t> update_time_ns;
    // A log estimator's estimate_log call, in ns, when timed.
    std::optional<std::int64_t> whole_log_time_ns;
    std::optional<RunFailure> failure;

    bool ok() const { return !failure.has_value(); }
};

// Runs `instance` (fresh: created for this log) over every sample of `log`, in order, passing
// each sample's missed_samples; a log estimator gets the whole log in one call, and its
// estimates are checked sample by sample in the same way (the first invalid one ends the run,
// the samples before it are kept). Throws std::invalid_argument only for a caller error: the log's
// joint count differs from the instance's, or its times do not strictly increase.
EstimationRun run_estimator(EstimatorInstance& instance, const PositionLog& log,
                            const RunOptions& options = {});

std::string_view run_failure_kind_name(RunFailureKind kind);  // "plugin_error", "invalid_output"

}  // namespace estbench
