// plan.csv: every run of the matrix in order, with its id (whatever the shard), written when a
// run starts. Resume finds finished runs by id; `estbench leaderboard` merges folders by it.
#pragma once

#include "results/planned_run.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

std::string plan_csv_text(const std::vector<PlannedRun>& plan);

// Atomically. Throws ReportWriteError.
void write_plan_csv(const std::filesystem::path& file, const std::vector<PlannedRun>& plan);

}  // namespace estbench
