// Misbehaves by speaking another ABI: a hand-written descriptor with ABI major version 99 (as
// a plugin built against a future, incompatible estbench would). The host must refuse it
// without calling any of its functions, and say which ABI it was built for.
#include <estbench/estimator_abi.h>

#include <cstdlib>

namespace {

// If the host ever called these, the test process would abort and the test fail.
estbench_status create(const estbench_create_args*, void**, char*, size_t) { std::abort(); }
estbench_status update(void*, const estbench_sample*, estbench_estimate*, char*, size_t) {
    std::abort();
}
void destroy(void*) { std::abort(); }

const estbench_descriptor descriptor = {
    99u,  // abi_version_major: not this host's
    0u,   // abi_version_minor
    sizeof(estbench_descriptor),
    "wrong_abi_major",
    "1.0.0",
    "A plugin built for ABI 99.0",
    1,        // is_causal
    0,        // reports_variance
    0u,       // warmup_samples
    0u,       // parameter_count
    nullptr,  // parameters
    &create,
    &update,
    &destroy,
    0.0,      // warmup_s (1.1)
    nullptr,  // tuning (1.1)
    nullptr,  // estimate_log (1.1)
};

}  // namespace

extern "C" __attribute__((visibility("default"))) const estbench_descriptor*
estbench_plugin_descriptor(void) {
    return &descriptor;
}
