// leaderboard.csv: per scenario x rate x sensor, estimator configurations ranked by mean
// velocity RMSE, causal and non-causal apart. Columns: the schema's list
// (docs/running-a-matrix.md, "The run folder schema"), then the remaining confidence intervals, the max-abs and NEES
// means, sample counts and the other timing figures. ns_* columns are host-dependent.
#pragma once

#include "results/leaderboard.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

std::string leaderboard_csv_header();
std::string leaderboard_csv_text(const std::vector<LeaderboardEntry>& board);

// Atomically. Throws ReportWriteError.
void write_leaderboard_csv(const std::filesystem::path& file,
                           const std::vector<LeaderboardEntry>& board);

}  // namespace estbench
