/* Misbehaves at load: a constructor that never returns. The scanner's time limit must end it
 * and the library must be listed as refused. */
#include "hostile_common.h"

__attribute__((constructor)) static void hang_on_load(void) {
    volatile int forever = 1;
    while (forever) {
    }
}

HOSTILE_DESCRIPTOR(descriptor, "load_hang", NULL, 0, hostile_create, hostile_update)
