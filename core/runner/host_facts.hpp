// Facts about this build and this host for provenance.json.
#pragma once

#include <cstddef>
#include <string>

namespace estbench {

struct BuildAndHost {
    std::string estbench_version;
    std::string git_commit;  // from `git rev-parse HEAD` in the source tree at run time, else
                             // the commit the binary was configured at, else "unknown"
    std::string git_state;   // "clean", "modified" or "unknown"
    std::string compiler;    // e.g. "GCC 12.2.0"
    std::string build_type;  // CMake build type
    std::string host_name;
    std::string host_cpu;    // the first "model name" of /proc/cpuinfo
    std::size_t logical_cpus = 0;
};

BuildAndHost build_and_host();

// The median time between two back-to-back steady_clock::now() calls (ns): what the per-update
// timing adds to every update it measures (tens of ns on a VM with kvm-clock). For provenance.
double steady_clock_overhead_ns();

// Now, as "2026-11-01T12:34:56Z".
std::string utc_now_iso8601();

}  // namespace estbench
