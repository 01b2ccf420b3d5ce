// From a matrix to its ordered lists: estimator configurations (the cartesian product of each
// entry's parameter sweeps) and cells (scenario x rate x sensor x seed). The order is part of
// the contract: runs.csv lists runs in it, and shards are cut from it.
#pragma once

#include "matrix/matrix_file.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace estbench {

// One estimator configuration: a plugin and the parameter values set in the matrix (in the
// order written; the plugin's defaults fill in the rest later).
struct EstimatorConfiguration {
    std::string plugin_id;
    std::vector<std::pair<std::string, double>> settings;
    std::string where;  // the matrix entry it came from
};

// Entries in file order; within an entry, the first parameter varies slowest.
std::vector<EstimatorConfiguration> expand_estimators(const Matrix& matrix);

// Indices into the matrix's scenario_files, rates_hz, sensors and seeds.
struct CellKey {
    std::size_t scenario = 0;
    std::size_t rate = 0;
    std::size_t sensor = 0;
    std::size_t seed = 0;
};

// Scenario-major, then rate, then sensor, seed fastest. A sensor that declares its rates
// (SensorModel::rates_hz) has no cells at the other rates.
std::vector<CellKey> expand_cells(const Matrix& matrix);

// One note per sensor with skipped rates: which, and the declaration that excludes them.
std::vector<std::string> skipped_combinations(const Matrix& matrix);

// Whether the keep rule asks for this cell's raw estimates.
bool keeps_estimates(const KeepRule& keep, const std::string& scenario_name, double rate_hz,
                     const std::string& sensor_name, std::uint64_t seed);

}  // namespace estbench
