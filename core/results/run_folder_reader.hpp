// Reads back what a run writes into its folder: the plan and the per-run result files (which
// have runs.csv's columns). The leaderboard is always computed from these files, so a whole
// run, a resumed run and merged shards aggregate exactly the same bytes.
#pragma once

#include "results/planned_run.hpp"
#include "results/run_row.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <vector>

namespace estbench {

// A run folder file that is missing or malformed; what() names the file and line.
class RunFolderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// plan.csv. Throws RunFolderError.
std::vector<PlannedRun> read_plan(const std::filesystem::path& file);

// A file with runs.csv's header (runs.csv itself, or one run's result file). Rows end at the
// end record ('#end,...') when the file has one (it is not checked here). Throws
// RunFolderError for a wrong header or a malformed row.
std::vector<RunRow> read_run_rows(const std::filesystem::path& file);

// The result of `run` from `dir`/runs, or nullopt if it has none yet. A result whose rows do
// not belong to the planned run, that is malformed, or that does not match its end record
// (cut short, a byte changed; results/end_record.hpp) throws RunFolderError naming the file.
std::optional<std::vector<RunRow>> read_run_result(const std::filesystem::path& dir,
                                                   const PlannedRun& run);

// Why the kept-estimates file of `run` in `dir` cannot be used (missing, or not matching its
// end record), or empty when it is whole.
std::string kept_estimates_problem(const std::filesystem::path& dir, const PlannedRun& run);

}  // namespace estbench
