/* Shared by the raw-C hostile test plugins: a well-formed ABI 1.0 estimator that answers
 * (q, 0, 0), which each plugin bends in one way. Written against estimator_abi.h only, as a
 * careless or hostile third party would, without the C++ SDK's safety nets. */
#ifndef ESTBENCH_HOSTILE_COMMON_H
#define ESTBENCH_HOSTILE_COMMON_H

#include <estbench/estimator_abi.h>

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

typedef struct hostile_instance {
    uint32_t joint_count;
    uint64_t samples_seen;
    double parameter[4];
} hostile_instance;

static estbench_status hostile_create(const estbench_create_args* args, void** instance,
                                      char* error, size_t error_capacity) {
    hostile_instance* self = (hostile_instance*)calloc(1, sizeof(hostile_instance));
    (void)error;
    (void)error_capacity;
    if (self == NULL) return ESTBENCH_STATUS_ERROR;
    self->joint_count = args->joint_count;
    for (uint32_t i = 0; i < args->parameter_count && i < 4; ++i)
        self->parameter[i] = args->parameter_values[i];
    *instance = self;
    return ESTBENCH_STATUS_OK;
}

static void hostile_answer(const hostile_instance* self, const estbench_sample* sample,
                           estbench_estimate* estimate) {
    for (uint32_t j = 0; j < self->joint_count; ++j) {
        estimate->position_rad[j] = sample->position_rad[j];
        estimate->velocity_rad_s[j] = 0.0;
        estimate->acceleration_rad_s2[j] = 0.0;
    }
}

static estbench_status hostile_update(void* instance, const estbench_sample* sample,
                                      estbench_estimate* estimate, char* error,
                                      size_t error_capacity) {
    hostile_instance* self = (hostile_instance*)instance;
    (void)error;
    (void)error_capacity;
    ++self->samples_seen;
    hostile_answer(self, sample, estimate);
    return ESTBENCH_STATUS_OK;
}

static void hostile_destroy(void* instance) { free(instance); }

#define HOSTILE_DESCRIPTOR(name, id_text, parameter_array, parameter_count_value, create_fn,   \
                           update_fn)                                                          \
    static const estbench_descriptor name = {ESTBENCH_ABI_VERSION_MAJOR,                       \
                                             ESTBENCH_ABI_VERSION_MINOR,                       \
                                             sizeof(estbench_descriptor),                      \
                                             id_text,                                          \
                                             "1.0.0",                                          \
                                             "Hostile test plugin " id_text,                   \
                                             1,                                                \
                                             0,                                                \
                                             0,                                                \
                                             parameter_count_value,                            \
                                             parameter_array,                                  \
                                             create_fn,                                        \
                                             update_fn,                                        \
                                             hostile_destroy};                                 \
    __attribute__((visibility("default"))) const estbench_descriptor* estbench_plugin_descriptor( \
        void) {                                                                                \
        return &name;                                                                          \
    }

#endif
