// tuned_leaderboard.csv: every tuned configuration scored on held-out seeds (tuned on all
// scenarios, on the scored scenario itself, or leave-one-scenario-out), and robustness.csv:
// what tuning on other motions costs. Fixed columns (tests/tuning/test_tuned_leaderboard_csv.cpp
// holds the golden headers); docs/tuning.md defines each.
#pragma once

#include "tuning/tuned_entry.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

std::string tuned_leaderboard_csv_header();
std::string tuned_leaderboard_csv_text(const std::vector<TunedEntry>& board);
void write_tuned_leaderboard_csv(const std::filesystem::path& file, const std::vector<TunedEntry>& board);

std::string robustness_csv_header();
std::string robustness_csv_text(const std::vector<RobustnessRow>& rows);
void write_robustness_csv(const std::filesystem::path& file, const std::vector<RobustnessRow>& rows);

}  // namespace estbench
