// Turns per-run result files into a run folder's tables: runs.csv (plan order), leaderboard.csv
// and estimates/index.csv. Used at the end of `estbench run` and by `estbench leaderboard`,
// which merges shard folders: both read the same files the same way, so a merged matrix has
// exactly the metric columns of one whole run.
#pragma once

#include "results/planned_run.hpp"

#include "results/run_folder_reader.hpp"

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

// Result or kept-estimates files that do not match their end record (cut short, a byte
// changed) or are malformed: what() names them all, one per line. No table is written then,
// rather than tables with fewer rows or a wrong number.
class DamagedFilesError : public RunFolderError {
public:
    explicit DamagedFilesError(std::vector<std::string> problems);
    const std::vector<std::string>& problems() const { return problems_; }

private:
    std::vector<std::string> problems_;  // "<file>: <what is wrong>"
};

// For every planned run with expected[i], takes its result from the first of `sources` that
// has one. Writes the tables into `output_dir`; kept estimates and truth windows found in other
// source folders are copied in. Throws DamagedFilesError naming every damaged result and
// kept-estimates file (before writing anything), ReportWriteError when a table cannot be
// written.
AggregationSummary aggregate_results(const std::vector<PlannedRun>& plan,
                                     const std::vector<bool>& expected,
                                     const std::vector<std::filesystem::path>& sources,
                                     const std::filesystem::path& output_dir);

}  // namespace estbench
