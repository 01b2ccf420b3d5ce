// `estbench leaderboard DIR...`: merges the folders of a sharded matrix run (or re-aggregates
// one folder) into one run folder with runs.csv, leaderboard.csv and provenance.json.
#pragma once

#include "runner/aggregation.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

struct MergeOptions {
    std::vector<std::filesystem::path> sources;  // run folders of one matrix (same plan.csv)
    std::filesystem::path output_dir;            // empty: the single source
    std::string command_line;
};

struct MergeSummary {
    AggregationSummary aggregation;  // over the runs of the sources' shards
    std::string coverage;            // "1/1" when the sources' shards cover the matrix, else "partial"
    std::size_t runs_not_covered = 0;  // planned runs in no source's shard
    std::vector<std::string> shards;   // each source's shard, "I/N"
};

// Throws RunFolderError when a source is not a run folder, is given twice, holds the same shard
// as another source, or the plans differ (not shards of one matrix); DamagedFilesError naming
// every damaged result or kept-estimates file (nothing is merged then); ReportWriteError when
// the output cannot be written. Missing runs are not an
// error here: see MergeSummary.
MergeSummary merge_run_folders(const MergeOptions& options);

}  // namespace estbench
