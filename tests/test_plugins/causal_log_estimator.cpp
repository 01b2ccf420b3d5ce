// Misbehaves by declaring an invalid ABI 1.1 descriptor: a whole-log entry point (estimate_log)
// on an estimator that says it is causal.
// The host must refuse it with a message that says so, without calling any of its functions.
#include "refused_descriptor.hpp"

namespace {
const estbench_tuning_range tuning[] = {{ESTBENCH_TUNING_LOG, 0.01, 0.5}};
}  // namespace

ESTBENCH_REFUSED_PLUGIN(refused::make_descriptor(
    "causal_log_estimator",
    "a whole-log entry point (estimate_log) on an estimator that says it is causal.", tuning,
    true))
