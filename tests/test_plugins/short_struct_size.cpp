// Does not misbehave, as ABI 1.0 defines it: a hand-written descriptor whose struct_size is the
// ABI 1.0 size, followed in memory by 1.1 fields holding values the host would refuse (a
// negative warm-up, an invalid tuning range, a whole-log entry point on a causal estimator). A
// host that reads no field past struct_size accepts it with the 1.0 meanings (warm-up 0 s, no
// tuning, sample by sample) and never calls estimate_log; it behaves like a finite difference.
#include <estbench/estimator_abi.h>

#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

struct State {
    double previous_t = 0.0;
    double previous_q = 0.0;
    bool started = false;
};

estbench_status create(const estbench_create_args* args, void** instance, char*, size_t) {
    if (args->joint_count != 1) return ESTBENCH_STATUS_ERROR;
    *instance = new (std::nothrow) State{};
    return *instance == nullptr ? ESTBENCH_STATUS_ERROR : ESTBENCH_STATUS_OK;
}
estbench_status update(void* instance, const estbench_sample* sample, estbench_estimate* out,
                       char*, size_t) {
    auto* s = static_cast<State*>(instance);
    const double q = sample->position_rad[0];
    out->position_rad[0] = q;
    out->velocity_rad_s[0] = s->started ? (q - s->previous_q) / (sample->time_s - s->previous_t)
                                        : 0.0;
    out->acceleration_rad_s2[0] = 0.0;
    s->previous_t = sample->time_s;
    s->previous_q = q;
    s->started = true;
    return ESTBENCH_STATUS_OK;
}
void destroy(void* instance) { delete static_cast<State*>(instance); }
// If the host ever called this, the test process would abort and the test fail.
estbench_status estimate_log(void*, const estbench_log_view*, estbench_log_estimate*, char*,
                             size_t) {
    std::abort();
}

const estbench_parameter_info parameters[] = {
    {"gain", "", 1.0, 0.0, 2.0, "unused"},
};
const estbench_tuning_range tuning[] = {{ESTBENCH_TUNING_LOG, -5.0, 50.0}};

estbench_descriptor make_descriptor() {
    estbench_descriptor d{};
    d.abi_version_major = ESTBENCH_ABI_VERSION_MAJOR;
    d.abi_version_minor = 0;
    d.struct_size = offsetof(estbench_descriptor, destroy) + sizeof(d.destroy);  // ABI 1.0
    d.id = "short_struct_size";
    d.version = "1.0.0";
    d.description = "A 1.0-sized descriptor with invalid 1.1 fields after its end";
    d.is_causal = 1;
    d.parameter_count = 1;
    d.parameters = parameters;
    d.create = &create;
    d.update = &update;
    d.destroy = &destroy;
    d.warmup_s = -1.0;       // past struct_size: must not be read
    d.tuning = tuning;       // past struct_size: must not be read
    d.estimate_log = &estimate_log;  // past struct_size: must never be called
    return d;
}

const estbench_descriptor descriptor = make_descriptor();

}  // namespace

extern "C" __attribute__((visibility("default"))) const estbench_descriptor*
estbench_plugin_descriptor(void) {
    return &descriptor;
}
