// One run of a matrix as planned: what plan.csv holds (the whole matrix, in order, whatever
// the shard), so that results can be found by id and merged from many folders.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace estbench {

struct PlannedRun {
    std::size_t index = 0;   // position in the matrix's run order (0-based)
    std::string run_id;      // 16 hex digits (core/matrix/run_identity.hpp)
    std::size_t cell = 0;    // position of its cell in the cell order (shards cut by cell)
    std::string estimator;   // plugin id
    std::string plugin_version;
    std::string params;
    bool causal = true;
    std::string scenario;
    double rate_hz = 0.0;
    std::string sensor;
    std::uint64_t seed = 0;
    std::size_t joint_count = 0;
    bool keep_estimates = false;
};

inline constexpr const char* kPlanColumns[] = {
    "index",  "run_id", "cell", "estimator",   "plugin_version", "params", "causal",
    "scenario", "rate_hz", "sensor", "seed", "joint_count", "keep_estimates"};

}  // namespace estbench
