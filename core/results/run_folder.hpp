// The layout of a run folder (see docs/running-a-matrix.md): one place for every path.
#pragma once

#include <filesystem>
#include <string>

namespace estbench::run_folder {

namespace fs = std::filesystem;

inline fs::path plan_file(const fs::path& dir) { return dir / "plan.csv"; }
inline fs::path matrix_copy(const fs::path& dir) { return dir / "matrix.yaml"; }
inline fs::path shard_file(const fs::path& dir) { return dir / "shard.txt"; }
inline fs::path settings_file(const fs::path& dir) { return dir / "settings.txt"; }
inline fs::path runs_dir(const fs::path& dir) { return dir / "runs"; }
inline fs::path run_result_file(const fs::path& dir, const std::string& run_id) {
    return runs_dir(dir) / (run_id + ".csv");
}
inline fs::path estimates_dir(const fs::path& dir) { return dir / "estimates"; }
inline std::string kept_estimates_name(const std::string& run_id) { return run_id + ".csv"; }
inline fs::path estimates_index(const fs::path& dir) { return estimates_dir(dir) / "index.csv"; }
inline fs::path truth_dir(const fs::path& dir) { return dir / "truth"; }
inline fs::path truth_window_file(const fs::path& dir, const std::string& scenario) {
    return truth_dir(dir) / (scenario + ".csv");
}
inline fs::path default_cache_dir(const fs::path& dir) { return dir / "cache"; }
inline fs::path runs_csv(const fs::path& dir) { return dir / "runs.csv"; }
inline fs::path leaderboard_csv(const fs::path& dir) { return dir / "leaderboard.csv"; }
inline fs::path provenance_json(const fs::path& dir) { return dir / "provenance.json"; }

}  // namespace estbench::run_folder
