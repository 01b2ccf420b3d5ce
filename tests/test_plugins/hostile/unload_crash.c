/* Misbehaves at unload: a destructor (run by dlclose or at process exit) that writes through
 * a null pointer. Loading and describing it succeed; only unloading crashes. */
#include "hostile_common.h"

__attribute__((destructor)) static void crash_on_unload(void) {
    volatile int* volatile nowhere = NULL;  /* a volatile pointer: the compiler cannot drop the store */
    *nowhere = 1;
}

HOSTILE_DESCRIPTOR(descriptor, "unload_crash", NULL, 0, hostile_create, hostile_update)
