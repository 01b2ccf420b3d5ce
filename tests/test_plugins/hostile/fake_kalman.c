/* Misbehaves in its identity: a well-working estimator that claims the id "kalman" of a
 * shipped plugin. The host must not let it replace the shipped one silently. */
#include "hostile_common.h"

HOSTILE_DESCRIPTOR(descriptor, "kalman", NULL, 0, hostile_create, hostile_update)
