/*
 * estbench estimator plugin ABI, version 1.1: the C boundary between the host and a plugin.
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
 * 1.1 added (each at the end of its struct, so every 1.0 plugin loads unchanged): the noise's
 * kind and standard deviation in estbench_create_args; warmup_s, per-parameter tuning ranges
 * and the optional whole-log entry point estimate_log in estbench_descriptor.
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
#define ESTBENCH_ABI_VERSION_MINOR 1u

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

/* 1.1: what kind of noise the sensor adds to each position. */
typedef enum estbench_noise_kind {
    ESTBENCH_NOISE_UNKNOWN = 0,
    ESTBENCH_NOISE_NONE = 1,      /* no noise (a pure encoder: quantization only) */
    ESTBENCH_NOISE_UNIFORM = 2,   /* uniform on [-noise_bound_rad, +noise_bound_rad] */
    ESTBENCH_NOISE_GAUSSIAN = 3   /* zero-mean normal, standard deviation noise_std_rad */
} estbench_noise_kind;

/* Everything an estimator is created with. */
typedef struct estbench_create_args {
    uint32_t struct_size;          /* sizeof(estbench_create_args) as the host compiled it */
    uint32_t joint_count;          /* >= 1 */
    double nominal_period_s;       /* nominal sample period T; actual steps may differ */
    estbench_sensor_info sensor;
    const double* parameter_values; /* parameter_count values, in the descriptor's order */
    uint32_t parameter_count;       /* equals the descriptor's parameter_count */

    /* --- 1.1. A 1.0 host's struct ends here: noise_kind then lies in its trailing padding,
     * so a plugin reads both fields only when struct_size covers noise_std_rad
     * (ESTBENCH_CREATE_ARGS_HAS_NOISE_STD below); otherwise they are UNKNOWN and NaN. --- */
    uint32_t noise_kind;            /* estbench_noise_kind */
    double noise_std_rad;           /* standard deviation of the noise alone (not quantization);
                                       0 for NONE, d/sqrt(3) for UNIFORM, NaN when unknown */
} estbench_create_args;

/* True when *args (a pointer) carries the 1.1 noise fields. */
#define ESTBENCH_CREATE_ARGS_HAS_NOISE_STD(args)                              \
    ((args)->struct_size >= offsetof(estbench_create_args, noise_std_rad) + \
                                sizeof(double))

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

/* 1.1: how a tuner may search one parameter (one entry per parameter, descriptor order). */
typedef enum estbench_tuning_scale {
    ESTBENCH_TUNING_FIXED = 0,    /* not tuned by default */
    ESTBENCH_TUNING_LINEAR = 1,
    ESTBENCH_TUNING_LOG = 2,      /* searched on log10(value); low > 0 */
    ESTBENCH_TUNING_INTEGER = 3   /* linear, rounded to an integer */
} estbench_tuning_scale;

typedef struct estbench_tuning_range {
    uint32_t scale;               /* estbench_tuning_scale */
    double low, high;             /* the search range, inside [min_value, max_value];
                                     ignored for FIXED */
} estbench_tuning_range;

/* 1.1: a whole log, for estimators that are not sample-by-sample (smoothers). Arrays are
 * sample-major: joint j of sample i is at [i * joint_count + j], joint_count as created. */
typedef struct estbench_log_view {
    uint32_t sample_count;
    const double* time_s;            /* sample_count, strictly increasing */
    const double* position_rad;      /* sample_count * joint_count */
    const uint32_t* missed_samples;  /* sample_count; as in estbench_sample */
} estbench_log_view;

/* 1.1: where estimate_log writes; each array sample_count * joint_count, sample-major. */
typedef struct estbench_log_estimate {
    double* position_rad;
    double* velocity_rad_s;
    double* acceleration_rad_s2;
    double* position_variance;       /* NULL unless reports_variance */
    double* velocity_variance;
    double* acceleration_variance;
} estbench_log_estimate;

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

    /* --- 1.1; a host reads each field only when struct_size covers it --- */
    double warmup_s;   /* estimates earlier than (first sample time + warmup_s) are not scored,
                          on top of warmup_samples; 0 = none */
    const estbench_tuning_range* tuning;  /* parameter_count entries, or NULL (nothing tuned) */
    /* NULL for sample-by-sample estimators. When set, the host creates an instance and calls
     * estimate_log ONCE with the whole log instead of calling update; is_causal must be 0.
     * update must still be set (a 1.0 host calls it): it should fail with a message. */
    estbench_status (*estimate_log)(void* instance, const estbench_log_view* log,
                                    estbench_log_estimate* estimate,
                                    char* error, size_t error_capacity);
} estbench_descriptor;

typedef const estbench_descriptor* (*estbench_entry_point)(void);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* ESTBENCH_ESTIMATOR_ABI_H */
