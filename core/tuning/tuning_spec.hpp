// The `tuning:` section of a matrix file: which estimators `estbench tune` tunes, over which
// search ranges, on which seeds, against which objective and with which evaluation budget.
// See docs/tuning.md. The other sections of the matrix (scenarios, rates, sensors, scoring,
// limits) are the matrix's own; sweeps in `estimators:` are left as they are.
#pragma once

#include "matrix/matrix_file.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace estbench {

// How one parameter is searched (mirrors the ABI 1.1 estbench_tuning_scale).
enum class SearchScale { fixed, linear, log, integer };

std::string_view search_scale_name(SearchScale scale);  // "fixed", "linear", "log", "integer"

struct SearchRange {
    SearchScale scale = SearchScale::fixed;
    double low = 0.0, high = 0.0;  // log: low > 0
};

// A matrix override for one plugin: ranges that replace (or add to) the declared ones, and
// parameters held at a value instead of searched.
struct TuningOverride {
    std::string plugin_id;
    struct Range {
        std::string parameter;
        SearchRange range;
        std::string where;  // "file:line: tuning.estimators.kalman.search.q"
    };
    std::vector<Range> search;
    struct Fixed {
        std::string parameter;
        double value = 0.0;
        std::string where;
    };
    std::vector<Fixed> fixed;
    std::string where;
};

// What is minimized: a mean, over the training scenarios, of each scenario's mean over
// training seeds x joints of one per-joint metric of the run (as runs.csv defines it).
enum class TuningMetric { vel_rmse, vel_nrmse, acc_rmse, acc_nrmse };

std::string_view tuning_metric_name(TuningMetric metric);

// How the training scenarios' values are combined. geometric: exp(mean(log v_s)), scale-free
// (scaling one scenario's errors by c scales the objective by c^(1/S) and moves no optimum),
// so a fast motion with ten times the errors does not decide the parameters of the others;
// arithmetic: mean(v_s), in the metric's unit (the protocol before issue 25).
enum class ScenarioMean { geometric, arithmetic };

std::string_view scenario_mean_name(ScenarioMean mean);

struct TuningBudget {
    // Evaluations of the shared global phase (NLopt GN_DIRECT_L on the all-scenario objective).
    std::size_t global_evaluations = 24;
    // Evaluations of each objective's local refinement (NLopt LN_BOBYQA from its best point).
    std::size_t local_evaluations = 12;
};

struct TuningSpec {
    bool present = false;  // the matrix has a `tuning:` section
    std::vector<std::uint64_t> training_seeds;
    std::vector<std::uint64_t> held_out_seeds;  // disjoint from training_seeds
    TuningMetric metric = TuningMetric::vel_rmse;
    ScenarioMean scenario_mean = ScenarioMean::geometric;
    TuningBudget budget;
    // A choice within a margin of its range's end widens that end (up to the parameter's
    // declared limit) and the objective is searched again, at most this many times.
    std::size_t max_widenings = 2;
    bool leave_one_scenario_out = true;
    // Transfer protocols (docs/tuning.md): the tuned_all choice of each other sensor at the
    // same rate, and of each neighbouring rate with the same sensor, scored on this cell.
    bool leave_one_sensor_out = true;
    bool leave_one_rate_out = true;
    // Plugins to tune, in order: every plugin named in `estimators:` (first appearance), then
    // those only named under tuning.estimators.
    std::vector<std::string> plugins;
    std::vector<TuningOverride> overrides;  // at most one per plugin

    const TuningOverride* override_for(const std::string& plugin_id) const;
};

// Reads the `tuning:` section of matrix.file (the file is read again: load_matrix checked the
// rest). Without the section: present = false and the defaults (training seeds: the first
// third of the matrix's seeds, at least one; held out: the others). Throws MatrixError naming
// file, line and key for a bad value, overlapping seeds or a scale without a valid range.
TuningSpec load_tuning_spec(const Matrix& matrix);

}  // namespace estbench
