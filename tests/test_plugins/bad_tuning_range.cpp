// Misbehaves by declaring an invalid ABI 1.1 descriptor: a tuning range (0.0001 to 0.5 s) that
// reaches below the parameter's minimum (0.001 s).
// The host must refuse it with a message that says so, without calling any of its functions.
#include "refused_descriptor.hpp"

namespace {
const estbench_tuning_range tuning[] = {{ESTBENCH_TUNING_LINEAR, 0.0001, 0.5}};
}  // namespace

ESTBENCH_REFUSED_PLUGIN(refused::make_descriptor(
    "bad_tuning_range",
    "a tuning range (0.0001 to 0.5 s) that reaches below the parameter's minimum (0.001 s).",
    tuning, false))
