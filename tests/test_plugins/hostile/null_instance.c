/* Misbehaves in create: returns ESTBENCH_STATUS_OK but leaves *instance NULL. The host must
 * call that an error naming the plugin, never call update on NULL. */
#include "hostile_common.h"

static estbench_status create_nothing(const estbench_create_args* args, void** instance,
                                      char* error, size_t error_capacity) {
    (void)args;
    (void)error;
    (void)error_capacity;
    *instance = NULL;
    return ESTBENCH_STATUS_OK;
}

HOSTILE_DESCRIPTOR(descriptor, "null_instance", NULL, 0, create_nothing, hostile_update)
