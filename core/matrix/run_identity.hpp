// A run's identity: the fields that decide its result. Its id is a hash of them, so that a
// result file found on disk belongs to exactly this run (and a changed scenario, sensor or
// scoring setting gives new ids instead of silently reusing old results).
#pragma once

#include "matrix/matrix_file.hpp"

#include <cstdint>
#include <string>

namespace estbench {

struct RunIdentity {
    std::string estimator;       // plugin id
    std::string plugin_version;
    std::string plugin_sha256;   // of the library file: two libraries never share a run id
    std::string params;          // canonical "name=value;..." (format_parameters)
    std::string scenario;        // name
    std::string scenario_hash;   // the scenario's content hash
    double truth_rate_hz = 0.0;
    double rate_hz = 0.0;
    std::string sensor;          // canonical text of the sensor model (sensor_identity_text)
    std::uint64_t seed = 0;
    MatrixScoring scoring;
    // The limits a run is held to (limits_identity_text) and, for a kept run, the keep window
    // (keep_identity_text): a changed timeout or window gives new ids, so --resume runs those
    // runs again rather than mixing results made under two settings. Empty: not part of the id.
    std::string limits;
    std::string keep;
};

// "timeout_s=..;memory_mib=..;cpu_time_s=.." (cpu_time_s "none" when unlimited).
std::string limits_identity_text(const Matrix& matrix);

// "window_s=begin,end" for a run that keeps its estimates; empty for one that does not.
std::string keep_identity_text(const KeepRule& keep, bool keeps_estimates);

// Every field of the sensor model, in a fixed order, numbers round-trip exact.
std::string sensor_identity_text(const SensorModel& sensor);

// 16 hex digits: the first 64 bits of SHA-256 of the fields, one per line.
std::string run_id(const RunIdentity& identity);

}  // namespace estbench
