// A cell's worker process: measures the cell's log once (scenario truth, sensor, rate, seed),
// then runs each of the cell's pending runs in its own child process with the time limit,
// writes each run's result file (runs/<id>.csv, atomically) and reports "done <index>
// <status>" lines to the runner through its pipe.
#pragma once

#include "results/planned_run.hpp"
#include "results/run_row.hpp"
#include "results/run_status.hpp"
#include "runner/child_process.hpp"
#include "runner/matrix_plan.hpp"
#include "series/kinematic_series.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

class ScoringTruth;

struct CellJob {
    const MatrixPlan& plan;
    std::size_t cell = 0;
    std::vector<std::size_t> runs;  // indices into plan.runs, all of this cell, pending
    const KinematicSeries& truth;
    std::filesystem::path output_dir;
    // `truth` prepared for scoring by the runner, shared by every cell of the scenario (null
    // when it cannot be: each run then reports why).
    const ScoringTruth* scoring_truth = nullptr;
};

// The limits of one run's worker process: the matrix's limits.memory_mib and cpu_time_s.
ChildLimits run_worker_limits(const Matrix& matrix);

// The body of the cell's worker process; returns its exit status. Never throws for a
// failing plugin: every run gets a result file. At a host failure (a file that cannot be
// written, a worker that cannot be created) it reports it and returns kHostFailureExitCode,
// leaving that run and the cell's later ones without a result.
int run_cell(const CellJob& job, int report_fd);

// The line a cell worker writes when run `run_index` met a host failure (runner/host_failure.hpp)
// and the cell stopped there, and its parser.
bool parse_host_failure_line(const std::string& line, std::size_t& run_index, std::string& text);

// The status-report line a cell worker writes for a finished run, and its parser.
std::string done_line(std::size_t run_index, RunStatus status);
bool parse_done_line(const std::string& line, std::size_t& run_index, RunStatus& status);

// Writes the run's result file (with its end record) atomically. Throws ReportWriteError.
void write_run_result(const std::filesystem::path& output_dir, const PlannedRun& run,
                      const std::vector<RunRow>& rows);

}  // namespace estbench
