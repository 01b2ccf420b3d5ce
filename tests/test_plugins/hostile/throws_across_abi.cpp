// Misbehaves at the C boundary: its create (when parameter `in_create` is 1) or its update (on
// the third sample) lets a C++ exception escape, which the ABI forbids. Written against the C
// ABI directly, so no SDK wrapper catches it. The host must report a plugin failure naming it.
#include "hostile_common.h"

#include <stdexcept>

namespace {

const estbench_parameter_info parameters[] = {
    {"in_create", "", 0.0, 0.0, 1.0, "1: throw from create instead of update"},
};

extern "C" estbench_status create_throwing(const estbench_create_args* args, void** instance,
                                           char* error, size_t error_capacity) {
    if (args->parameter_count > 0 && args->parameter_values[0] != 0.0)
        throw std::runtime_error("thrown out of create");
    return hostile_create(args, instance, error, error_capacity);
}

extern "C" estbench_status update_throwing(void* instance, const estbench_sample* sample,
                                           estbench_estimate* estimate, char* error,
                                           size_t error_capacity) {
    auto* self = static_cast<hostile_instance*>(instance);
    if (++self->samples_seen == 3) throw std::runtime_error("thrown out of update");
    hostile_answer(self, sample, estimate);
    (void)error;
    (void)error_capacity;
    return ESTBENCH_STATUS_OK;
}

}  // namespace

extern "C" {
HOSTILE_DESCRIPTOR(descriptor, "throws_across_abi", parameters, 1, create_throwing,
                   update_throwing)
}
