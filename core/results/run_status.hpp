// How a run ended. Failures are data: each is a status in runs.csv with a message.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace estbench {

enum class RunStatus {
    ok,              // scored
    crashed,         // the worker process died (a signal, or an exit without a result)
    timeout,         // still running after the matrix's limits.timeout_s; killed
    error,           // the plugin reported an error (create or update), or the cell's truth or
                     // measurement could not be made
    invalid_output,  // an estimate was NaN, infinite or beyond its physical bound
                     // (plugin_host/output_bounds.hpp), or a variance negative
    failed_to_load,  // the plugin could not be found or loaded
    out_of_memory,   // the worker failed at its memory limit (limits.memory_mib, RLIMIT_AS)
    cpu_time_exceeded,  // the worker used more CPU time than limits.cpu_time_s (RLIMIT_CPU)
};

inline std::string_view run_status_name(RunStatus status) {
    switch (status) {
        case RunStatus::ok: return "ok";
        case RunStatus::crashed: return "crashed";
        case RunStatus::timeout: return "timeout";
        case RunStatus::error: return "error";
        case RunStatus::invalid_output: return "invalid_output";
        case RunStatus::failed_to_load: return "failed_to_load";
        case RunStatus::out_of_memory: return "out_of_memory";
        case RunStatus::cpu_time_exceeded: return "cpu_time_exceeded";
    }
    return "error";
}

inline std::optional<RunStatus> parse_run_status(std::string_view text) {
    for (RunStatus s : {RunStatus::ok, RunStatus::crashed, RunStatus::timeout, RunStatus::error,
                        RunStatus::invalid_output, RunStatus::failed_to_load,
                        RunStatus::out_of_memory, RunStatus::cpu_time_exceeded})
        if (run_status_name(s) == text) return s;
    return std::nullopt;
}

}  // namespace estbench
