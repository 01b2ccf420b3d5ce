/*
 * estbench estimator plugin ABI, version 1.0: the C boundary between the host and a plugin.
 *
 * A plugin is a shared library that exports one C function,
 *
 *     const estbench_descriptor* estbench_plugin_descriptor(void);
 *
 * returning a pointer to a descriptor with static storage duration. The descriptor begins with
 * the ABI major and minor version and its own size (as LV2 and OpenFX do), so that a host reads
 * those three fields first and refuses a plugin whose major version differs from its own.
 * A minor version adds fields at the end only; a host reads no field past struct_size.
 *
 * Only plain C types and arrays of double cross this boundary: no exceptions, no STL, no Eigen.
 * Most plugin authors never touch this file: estimator.hpp wraps it in an ordinary C++ class
 * and one macro.
 *
 * Units: time in seconds, positions in rad, velocities in rad/s, accelerations in rad/s^2,
 * variances in the square of those units.
 */
#ifndef ESTBENCH_ESTIMATOR_ABI_H
#define ESTBENCH_ESTIMATOR_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define ESTBENCH_ABI_VERSION_MAJOR 1u
#define ESTBENCH_ABI_VERSION_MINOR 0u

/* The name of the one exported entry point. */
#define ESTBENCH_ENTRY_POINT_NAME "estbench_plugin_descriptor"

/* Result of every call that can fail. On ESTBENCH_STATUS_ERROR the callee has written a
 * NUL-terminated message of at most error_capacity bytes into the caller's error buffer. */
typedef enum estbench_status {
    ESTBENCH_STATUS_OK = 0,
    ESTBENCH_STATUS_ERROR = 1
} estbench_status;

/* One tunable parameter. Values cross the boundary as doubles (an integer parameter such as a
 * window length is a double with an integral value; the range says so). */
typedef struct estbench_parameter_info {
    const char* name;          /* identifier: [a-z0-9_]+, unique within the plugin */
    const char* unit;          /* e.g. "rad", "s", "samples", "(rad/s^3)^2", "" if dimensionless */
    double default_value;
    double min_value;          /* allowed range, inclusive */
    double max_value;
    const char* documentation; /* one line */
} estbench_parameter_info;

/* What the host knows about the position sensor. A field is NaN when it is not known. */
typedef struct estbench_sensor_info {
    double noise_bound_rad;       /* d: |noise| <= d (uniform noise on [-d, d], or a 3-sigma bound) */
    double quantization_step_rad; /* encoder step; 0 or NaN when the positions are not quantized */
} estbench_sensor_info;

/* Everything an estimator is created with. */
typedef struct estbench_create_args {
    uint32_t struct_size;          /* sizeof(estbench_create_args) as the host compiled it */
    uint32_t joint_count;          /* >= 1 */
    double nominal_period_s;       /* nominal sample period T; actual steps may differ */
    estbench_sensor_info sensor;
    const double* parameter_values; /* parameter_count values, in the descriptor's order */
    uint32_t parameter_count;       /* equals the descriptor's parameter_count */
} estbench_create_args;

/* One sample fed to the estimator. */
typedef struct estbench_sample {
    double time_s;                /* strictly increasing from one call to the next */
    const double* position_rad;   /* joint_count measured positions */
    uint32_t missed_samples;      /* samples known to be lost since the previous call (a gap);
                                     0 when none or unknown. time_s already reflects the gap. */
} estbench_sample;

/* Where the estimator writes its answer for one sample. Every array holds joint_count doubles.
 * The variance arrays are NULL unless the descriptor says reports_variance. */
typedef struct estbench_estimate {
    double* position_rad;
    double* velocity_rad_s;
    double* acceleration_rad_s2;
    double* position_variance;      /* rad^2 */
    double* velocity_variance;      /* (rad/s)^2 */
    double* acceleration_variance;  /* (rad/s^2)^2 */
} estbench_estimate;

typedef struct estbench_descriptor {
    /* --- fixed prefix: never moves, in any ABI version --- */
    uint32_t abi_version_major;     /* ESTBENCH_ABI_VERSION_MAJOR the plugin was built with */
    uint32_t abi_version_minor;     /* ESTBENCH_ABI_VERSION_MINOR the plugin was built with */
    uint32_t struct_size;           /* sizeof(estbench_descriptor) as the plugin compiled it */

    /* --- identity --- */
    const char* id;                 /* [a-z0-9_]+, unique among loaded plugins */
    const char* version;            /* the estimator's own version, e.g. "1.2.0" */
    const char* description;        /* one line */
    int32_t is_causal;              /* 1: each estimate uses only samples up to the current one */
    int32_t reports_variance;       /* 1: the variance arrays of estbench_estimate are filled */
    uint32_t warmup_samples;        /* the first warmup_samples estimates are not scored */

    /* --- parameters --- */
    uint32_t parameter_count;
    const estbench_parameter_info* parameters;

    /* --- life cycle; every function must return, never throw or longjmp ---
     * create: builds an instance in *instance. Parameter values were range-checked by the host.
     * update: consumes one sample and writes the estimate for that sample's time.
     * destroy: frees an instance (NULL is allowed). */
    estbench_status (*create)(const estbench_create_args* args, void** instance,
                              char* error, size_t error_capacity);
    estbench_status (*update)(void* instance, const estbench_sample* sample,
                              estbench_estimate* estimate, char* error, size_t error_capacity);
    void (*destroy)(void* instance);
} estbench_descriptor;

typedef const estbench_descriptor* (*estbench_entry_point)(void);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* ESTBENCH_ESTIMATOR_ABI_H */
