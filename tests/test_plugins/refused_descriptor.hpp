// Shared body of the test plugins whose ABI 1.1 descriptor the host must refuse at load
// (bad_log_tuning, bad_tuning_range, causal_log_estimator): one window_s parameter, life-cycle
// functions that abort if the host ever calls them, and a descriptor that differs from a valid
// one only in what the including file passes.
#ifndef ESTBENCH_TEST_PLUGINS_REFUSED_DESCRIPTOR_HPP
#define ESTBENCH_TEST_PLUGINS_REFUSED_DESCRIPTOR_HPP

#include <estbench/estimator_abi.h>

#include <cstdlib>

namespace refused {

// If the host ever called these, the test process would abort and the test fail.
inline estbench_status create(const estbench_create_args*, void**, char*, size_t) { std::abort(); }
inline estbench_status update(void*, const estbench_sample*, estbench_estimate*, char*, size_t) {
    std::abort();
}
inline void destroy(void*) { std::abort(); }
inline estbench_status estimate_log(void*, const estbench_log_view*, estbench_log_estimate*, char*,
                                    size_t) {
    std::abort();
}

inline const estbench_parameter_info parameters[] = {
    {"window_s", "s", 0.1, 0.001, 1.0, "a window length"},
};

// A causal estimator with `parameters` and the given tuning range; with_log_entry sets
// estimate_log as well.
inline estbench_descriptor make_descriptor(const char* id, const char* description,
                                           const estbench_tuning_range* tuning,
                                           bool with_log_entry) {
    estbench_descriptor d{};
    d.abi_version_major = ESTBENCH_ABI_VERSION_MAJOR;
    d.abi_version_minor = ESTBENCH_ABI_VERSION_MINOR;
    d.struct_size = sizeof(estbench_descriptor);
    d.id = id;
    d.version = "1.1.0";
    d.description = description;
    d.is_causal = 1;
    d.parameter_count = 1;
    d.parameters = parameters;
    d.create = &create;
    d.update = &update;
    d.destroy = &destroy;
    d.tuning = tuning;
    d.estimate_log = with_log_entry ? &estimate_log : nullptr;
    return d;
}

}  // namespace refused

#define ESTBENCH_REFUSED_PLUGIN(descriptor_value)                                      \
    extern "C" __attribute__((visibility("default"))) const estbench_descriptor*     \
    estbench_plugin_descriptor(void) {                                                \
        static const estbench_descriptor descriptor = descriptor_value;               \
        return &descriptor;                                                           \
    }

#endif  // ESTBENCH_TEST_PLUGINS_REFUSED_DESCRIPTOR_HPP
