/* Misbehaves in update, in the way its parameter `mode` picks, at sample `at_sample` (1-based):
 *   0 behaves (answers q, 0, 0)      1 writes through a null pointer (SIGSEGV)
 *   2 abort() (SIGABRT)              3 never returns (busy loop)
 *   4 exit(0): a "success" exit with no result
 *   5 runaway allocation: 16 MiB blocks, each touched, until malloc fails, then writes
 *     through the NULL it got (as careless C code does)
 *   6 forks a child that sleeps an hour holding every inherited descriptor, then goes on
 *     normally (the run must still finish as soon as the worker exits, and the child die)
 *   7 chdir("/") then goes on normally (the host's relative paths must not move)
 *   8 answers a finite but absurd velocity of 1e300 rad/s */
#include "hostile_common.h"

#include <unistd.h>

static const estbench_parameter_info parameters[] = {
    {"mode", "", 0.0, 0.0, 8.0, "which misbehaviour (see the source)"},
    {"at_sample", "samples", 6.0, 1.0, 1e9, "the 1-based sample at which it misbehaves"},
};

static void run_away(void) {
    for (;;) {
        const size_t block_bytes = (size_t)16 << 20;
        char* block = (char*)malloc(block_bytes);
        if (block == NULL) {
            volatile char* volatile nowhere = NULL;
            *nowhere = 1;
        }
        memset(block, 1, block_bytes);  /* touched: resident, not only reserved */
    }
}

static estbench_status update_misbehaving(void* instance, const estbench_sample* sample,
                                          estbench_estimate* estimate, char* error,
                                          size_t error_capacity) {
    hostile_instance* self = (hostile_instance*)instance;
    const int mode = (int)self->parameter[0];
    (void)error;
    (void)error_capacity;
    hostile_answer(self, sample, estimate);
    if (++self->samples_seen != (uint64_t)self->parameter[1]) return ESTBENCH_STATUS_OK;
    switch (mode) {
        case 1: {
            volatile int* volatile nowhere = NULL;  /* a volatile pointer: the compiler cannot drop the store */
            *nowhere = 1;
            break;
        }
        case 2: abort();
        case 3: {
            volatile int forever = 1;
            while (forever) {
            }
            break;
        }
        case 4: exit(0);
        case 5: run_away(); break;
        case 6:
            if (fork() == 0) {
                sleep(3600);
                _exit(0);
            }
            break;
        case 7:
            if (chdir("/") != 0) return ESTBENCH_STATUS_ERROR;
            break;
        case 8: estimate->velocity_rad_s[0] = 1e300; break;
        default: break;
    }
    return ESTBENCH_STATUS_OK;
}

HOSTILE_DESCRIPTOR(descriptor, "misbehaves", parameters, 2, hostile_create, update_misbehaving)
