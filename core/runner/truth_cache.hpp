// The simulated truth of a scenario, cached on disk so that it is simulated once and reused by
// every run, every resume and every matrix that names the same scenario at the same truth rate.
// Binary (little-endian doubles), written atomically; a file that does not read back whole is
// treated as absent and simulated again.
#pragma once

#include "series/kinematic_series.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace estbench {

// SHA-256 of the source files that make a truth (core/sim, robot, trajectory, scenario), taken
// at configure time: part of the cache key, so that a changed simulator simulates again.
std::string truth_code_version();

// The cache file for a scenario: <cache_dir>/truth-<first 16 hex digits of
// sha256(format version, content hash, truth rate, truth_code_version())>.bin
std::filesystem::path truth_cache_file(const std::filesystem::path& cache_dir,
                                       const std::string& scenario_content_hash,
                                       double truth_rate_hz);

// Throws ReportWriteError (core/report/atomic_file.hpp) if the file cannot be written.
void save_truth(const std::filesystem::path& file, const KinematicSeries& truth);

// nullopt if the file is absent, truncated or not a truth cache of this format.
std::optional<KinematicSeries> load_truth(const std::filesystem::path& file);

}  // namespace estbench
