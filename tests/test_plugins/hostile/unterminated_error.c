/* Misbehaves in update: reports an error and fills the whole error buffer with 'x' without a
 * terminating NUL (and create does the same when its parameter `in_create` is 1). A host that
 * reads the message as a C string reads past the buffer. */
#include "hostile_common.h"

static const estbench_parameter_info parameters[] = {
    {"in_create", "", 0.0, 0.0, 1.0, "1: fail in create instead of update"},
};

static estbench_status create_maybe_failing(const estbench_create_args* args, void** instance,
                                            char* error, size_t error_capacity) {
    if (args->parameter_count > 0 && args->parameter_values[0] != 0.0) {
        memset(error, 'x', error_capacity);
        return ESTBENCH_STATUS_ERROR;
    }
    return hostile_create(args, instance, error, error_capacity);
}

static estbench_status update_unterminated(void* instance, const estbench_sample* sample,
                                           estbench_estimate* estimate, char* error,
                                           size_t error_capacity) {
    (void)instance;
    (void)sample;
    (void)estimate;
    memset(error, 'x', error_capacity);
    return ESTBENCH_STATUS_ERROR;
}

HOSTILE_DESCRIPTOR(descriptor, "unterminated_error", parameters, 1, create_maybe_failing,
                   update_unterminated)
