// One run, as its worker process executes it: a fresh estimator over the cell's measured log,
// timed per update (no I/O in the timed loop), checked for finite output, scored against the
// truth; the raw estimates kept when the matrix asks. Failures become statuses, not exceptions.
#pragma once

#include "matrix/matrix_file.hpp"
#include "report/kept_estimates.hpp"
#include "results/planned_run.hpp"
#include "results/run_row.hpp"
#include "runner/matrix_plan.hpp"
#include "series/kinematic_series.hpp"
#include "sensor/sensor_model.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

class ScoringTruth;

struct RunInputs {
    const PlannedRun& run;
    const ResolvedConfiguration& configuration;
    const KinematicSeries& truth;
    const PositionLog& log;
    const SensorModel& sensor;
    const MatrixScoring& scoring;
    TimeWindow keep_window;
    std::filesystem::path output_dir;  // kept estimates go to <output_dir>/estimates/<id>.csv
    // `truth` prepared for scoring, shared by the cell's runs (null: prepared per run).
    const ScoringTruth* scoring_truth = nullptr;
};

// Rows of runs.csv for the run (one per joint), with status ok, error or invalid_output.
// Throws ReportWriteError when the kept estimates cannot be written: the host's failure.
std::vector<RunRow> execute_run(const RunInputs& inputs);

// One row per joint, every metric empty: a run that produced no scores.
std::vector<RunRow> failure_rows(const PlannedRun& run, RunStatus status, const std::string& message);

}  // namespace estbench
