// A failure of the host, not of the estimator: the disk is full, a file cannot be written, a
// worker process cannot be created, the truth cache cannot be written. It is never recorded as
// a run's result (a status would stay in the folder and --resume would keep it): the run stops,
// names the failure, and the runs it did not finish have no result file, so --resume runs them.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace estbench {

class HostError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// `estbench run` was stopped by SIGINT or SIGTERM; the results written so far stay.
class RunInterrupted : public std::runtime_error {
public:
    RunInterrupted(int signal_number, const std::string& what)
        : std::runtime_error(what), signal(signal_number) {}
    int signal;
};

// The exit status of a worker process (truth, cell or run) that met a host failure
// (EX_CANTCREAT of sysexits.h: "a (user specified) output file cannot be created").
inline constexpr int kHostFailureExitCode = 73;

// The line a worker writes to its pipe before it exits with kHostFailureExitCode.
inline constexpr std::string_view kHostFailurePrefix = "host_error ";

}  // namespace estbench
