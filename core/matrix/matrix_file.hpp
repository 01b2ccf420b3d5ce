// The scenario matrix file (YAML): what to run. See docs/running-a-matrix.md for every key.
// load_matrix reads and checks the file; expansion.hpp turns it into cells and runs.
#pragma once

#include "sensor/sensor_model.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace estbench {

// One `estimators:` entry: a plugin and its parameters, where each parameter is one value or a
// list of values to sweep (the configurations are the cartesian product, in the order written).
struct EstimatorSweep {
    std::string plugin_id;
    struct Parameter {
        std::string name;
        std::vector<double> values;
    };
    std::vector<Parameter> parameters;
    std::string where;  // "file:line: estimators[i]", for errors found later (e.g. a bad name)
};

// Scoring settings shared by every run (see core/scoring/scores.hpp).
struct MatrixScoring {
    double warmup_s = 0.0;              // estimates before this time are not scored
    double delay_search_min_s = -0.05;  // delay search range for tau*
    double delay_search_max_s = 0.5;
};

// Which cells keep their raw estimates (for plots), and the time window kept.
// An absent filter matches everything.
struct KeepRule {
    std::optional<std::vector<std::string>> scenarios;  // scenario names
    std::optional<std::vector<double>> rates_hz;
    std::optional<std::vector<std::string>> sensors;
    std::optional<std::vector<std::uint64_t>> seeds;
    double window_begin_s = 0.0;
    double window_end_s = 2.5;
    bool keep_nothing = false;  // `keep: none`
    std::string where;          // for errors found later (a scenario name that does not exist)
};

struct Matrix {
    std::filesystem::path file;
    std::string sha256;  // of the file's bytes
    std::string name;    // default run folder: results/<name>
    std::vector<std::filesystem::path> scenario_files;  // resolved against the file's folder
    std::vector<std::string> scenario_where;            // "file:line: scenarios[i]"
    std::vector<double> rates_hz;
    std::vector<SensorModel> sensors;                   // name = the key in `sensors:`
    std::vector<std::uint64_t> seeds;
    std::vector<EstimatorSweep> estimators;
    double truth_rate_hz = 10000.0;  // the dense truth every sensor samples
    MatrixScoring scoring;
    double timeout_s = 120.0;        // per run: an estimator still running after this is killed
    // Per run worker: address space (RLIMIT_AS), MiB. 8 GiB: two jobs on a 24 GiB machine
    // leave 8 GiB to the system and the runner.
    double memory_limit_mib = 8192.0;
    std::optional<double> cpu_time_limit_s;  // per run worker (RLIMIT_CPU); none by default
    KeepRule keep;
};

// Reads and checks a matrix file. Throws MatrixError ("file:line: key: expected ...") for a
// file that cannot be read, bad YAML, an unknown key, a wrong type or value, a duplicate name,
// or a rate that does not divide the truth rate for a sensor without timestamp jitter.
Matrix load_matrix(const std::filesystem::path& file);

}  // namespace estbench
