// Turns per-run result files into a run folder's tables: runs.csv (plan order), leaderboard.csv
// and estimates/index.csv. Used at the end of `estbench run` and by `estbench leaderboard`,
// which merges shard folders: both read the same files the same way, so a merged matrix has
// exactly the metric columns of one whole run.
#pragma once

#include "results/planned_run.hpp"

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace estbench {

struct AggregationSummary {
    std::size_t expected = 0;  // planned runs this folder should hold
    std::size_t found = 0;     // of those, with a result
    std::map<std::string, std::size_t> by_status;
    std::size_t missing() const { return expected - found; }
};

// For every planned run with expected[i], takes its result from the first of `sources` that
// has one. Writes the tables into `output_dir`; kept estimates and truth windows found in other
// source folders are copied in. Throws RunFolderError for a malformed result file and
// ReportWriteError when a table cannot be written.
AggregationSummary aggregate_results(const std::vector<PlannedRun>& plan,
                                     const std::vector<bool>& expected,
                                     const std::vector<std::filesystem::path>& sources,
                                     const std::filesystem::path& output_dir);

}  // namespace estbench
