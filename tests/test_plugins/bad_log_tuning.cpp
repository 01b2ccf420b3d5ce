// Misbehaves by declaring an invalid ABI 1.1 descriptor: a log-scale tuning range whose low end
// is 0 (log10 of 0 does not exist).
// The host must refuse it with a message that says so, without calling any of its functions.
#include <estbench/estimator_abi.h>

#include <cstdlib>

namespace {

// If the host ever called these, the test process would abort and the test fail.
estbench_status create(const estbench_create_args*, void**, char*, size_t) { std::abort(); }
estbench_status update(void*, const estbench_sample*, estbench_estimate*, char*, size_t) {
    std::abort();
}
void destroy(void*) { std::abort(); }
[[maybe_unused]] estbench_status estimate_log(void*, const estbench_log_view*,
                                              estbench_log_estimate*, char*, size_t) {
    std::abort();
}

const estbench_parameter_info parameters[] = {
    {"window_s", "s", 0.1, 0.001, 1.0, "a window length"},
};
const estbench_tuning_range tuning[] = {{ESTBENCH_TUNING_LOG, 0.0, 0.5}};

estbench_descriptor make_descriptor() {
    estbench_descriptor d{};
    d.abi_version_major = ESTBENCH_ABI_VERSION_MAJOR;
    d.abi_version_minor = ESTBENCH_ABI_VERSION_MINOR;
    d.struct_size = sizeof(estbench_descriptor);
    d.id = "bad_log_tuning";
    d.version = "1.1.0";
    d.description = "a log-scale tuning range whose low end is 0 (log10 of 0 does not exist).";
    d.is_causal = 1;
    d.parameter_count = 1;
    d.parameters = parameters;
    d.create = &create;
    d.update = &update;
    d.destroy = &destroy;
    d.tuning = tuning;
    d.estimate_log = nullptr;
    return d;
}

const estbench_descriptor descriptor = make_descriptor();

}  // namespace

extern "C" __attribute__((visibility("default"))) const estbench_descriptor*
estbench_plugin_descriptor(void) {
    return &descriptor;
}
