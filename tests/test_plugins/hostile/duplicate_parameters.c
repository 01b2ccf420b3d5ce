/* Misbehaves in its descriptor: two parameters with the same name "gain". The scanner must
 * refuse it (a matrix entry `gain: 2` could not say which one it sets). */
#include "hostile_common.h"

static const estbench_parameter_info parameters[] = {
    {"gain", "", 1.0, 0.0, 10.0, "first gain"},
    {"gain", "", 2.0, 0.0, 10.0, "second gain, same name"},
};

HOSTILE_DESCRIPTOR(descriptor, "duplicate_parameters", parameters, 2, hostile_create,
                   hostile_update)
