/* Misbehaves at load: a constructor that calls exit(0), which would end the host with a
 * success status and no output if the host loaded it in its own process. */
#include "hostile_common.h"

__attribute__((constructor)) static void exit_on_load(void) { exit(0); }

HOSTILE_DESCRIPTOR(descriptor, "load_exit", NULL, 0, hostile_create, hostile_update)
