/* Misbehaves at load: a constructor that writes through a null pointer (SIGSEGV) as soon as
 * the library is dlopen()ed, before any estbench code runs. The host must refuse it from its
 * scanner process and go on with every other plugin. */
#include "hostile_common.h"

__attribute__((constructor)) static void crash_on_load(void) {
    volatile int* volatile nowhere = NULL;  /* a volatile pointer: the compiler cannot drop the store */
    *nowhere = 1;
}

HOSTILE_DESCRIPTOR(descriptor, "load_crash", NULL, 0, hostile_create, hostile_update)
