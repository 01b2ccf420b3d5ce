// Reads a joint-position log file into a PositionLog: the one entry point of this module.
#pragma once

#include "input/log_format.hpp"
#include "input/log_read_error.hpp"
#include "series/kinematic_series.hpp"

#include <cstdint>
#include <filesystem>

namespace estbench {

struct LoadedLog {
    PositionLog log;
    LogFormat format = LogFormat::plain;  // the format that was read (never automatic)
    // rostopic logs: the first header stamp (ns since the epoch). Times in `log` are relative to
    // it, t = (stamp - time_origin_ns) / 1e9 s, which keeps sub-microsecond resolution that
    // absolute epoch seconds in a double would lose. 0 for plain logs (times as written).
    std::int64_t time_origin_ns = 0;
};

// Reads `file` in `format` (automatic: from the header). Guarantees at least one sample, at
// least one joint, finite positions and strictly increasing times. Throws LogReadError, which
// names the file, line and column, on every malformed input; never crashes.
LoadedLog read_position_log(const std::filesystem::path& file,
                            LogFormat format = LogFormat::automatic);

}  // namespace estbench
