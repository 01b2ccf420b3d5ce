// The settings that decide a run folder's results beyond what plan.csv lists: the limits, the
// keep window, the scoring options, the truth rate, the truth code's version, each plugin's
// library hash and each scenario's content hash. All of them are in the run ids (or the truth
// cache key), so a changed setting gives new runs; this text, kept as <folder>/settings.txt,
// lets `--resume` name what changed instead of only noticing that something did.
#pragma once

#include "runner/matrix_plan.hpp"

#include <string>
#include <vector>

namespace estbench {

// "key=value" lines in a fixed order, numbers round-trip exact.
std::string run_settings_text(const MatrixPlan& plan);

// One line per setting that differs: "limits.timeout_s: 30 -> 10", "plugin kalman sha256:
// (none) -> 3f..". Empty when the texts agree.
std::vector<std::string> run_settings_changes(const std::string& before, const std::string& now);

}  // namespace estbench
