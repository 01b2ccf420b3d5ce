// provenance.json: where a run folder's numbers came from (ompl's habit: the provenance block
// before the results). Timing columns are host-dependent; this file says so and names the host.
#pragma once

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace estbench {

struct PluginProvenance {
    std::string id;
    std::string version;
    std::string file;
    std::string sha256;  // of the .so file
};

struct ScenarioProvenance {
    std::string name;
    std::string file;
    std::string content_hash;  // the scenario module's content hash (keys the truth cache)
    bool allow_unrealistic = false;  // the scenario turned the realism guards off
};

struct Provenance {
    std::string estbench_version;
    std::string git_commit;    // "unknown" outside a git checkout
    std::string git_state;     // "clean", "modified" or "unknown"
    std::string command_line;
    std::string date_utc;      // ISO 8601
    std::string host_name;
    std::string host_cpu;      // /proc/cpuinfo model name
    std::size_t host_logical_cpus = 0;
    std::string compiler;
    std::string build_type;
    std::string matrix_file;
    std::string matrix_sha256;
    std::string shard;         // "I/N", "1/1" for a whole run, "merged" for a merge
    std::size_t jobs = 0;
    double truth_rate_hz = 0.0;
    std::vector<PluginProvenance> plugins;
    std::vector<ScenarioProvenance> scenarios;
    std::map<std::string, std::size_t> runs_by_status;  // in this folder's runs.csv
    std::size_t runs_planned = 0;   // in this folder's share of the matrix
    std::size_t runs_missing = 0;   // planned but without a result
    double wall_time_s = 0.0;       // of this command
    std::vector<std::string> host_dependent_columns;
    double clock_overhead_ns = 0.0;  // median gap of two back-to-back steady_clock reads (ns)
    std::vector<std::string> merged_from;           // `estbench leaderboard` inputs
    std::vector<std::string> merged_provenance_json;  // their provenance.json texts, verbatim
};

std::string provenance_json_text(const Provenance& provenance);

// Atomically. Throws ReportWriteError.
void write_provenance_json(const std::filesystem::path& file, const Provenance& provenance);

}  // namespace estbench
