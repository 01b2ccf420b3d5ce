// Misbehaves by declaring an invalid ABI 1.1 descriptor: a log-scale tuning range whose low end
// is 0 (log10 of 0 does not exist).
// The host must refuse it with a message that says so, without calling any of its functions.
#include "refused_descriptor.hpp"

namespace {
const estbench_tuning_range tuning[] = {{ESTBENCH_TUNING_LOG, 0.0, 0.5}};
}  // namespace

ESTBENCH_REFUSED_PLUGIN(refused::make_descriptor(
    "bad_log_tuning", "a log-scale tuning range whose low end is 0 (log10 of 0 does not exist).",
    tuning, false))
