// Transparent huge pages for the worker processes' heaps.
//
// Every estimator run is a fresh process that allocates its estimates, timings and scoring
// buffers anew: at 10 kHz tens of MB, touched once. With 4 KiB pages that is ~10^4 page faults
// per run, which on a virtual machine cost several microseconds each: on the 2-core Debian 12
// VM the default matrix spent a quarter of its CPU time in them. glibc (2.35 and later) backs
// its large allocations with transparent huge pages when the tunable glibc.malloc.hugetlb=1
// is set, and the heap's growth and mmap thresholds decide how large those allocations' ranges
// are (huge_pages.cpp); tunables are read at process start only, so `estbench run` re-executes
// itself once with them set. The outputs are the same bytes either way: only the cost changes.
#pragma once

namespace estbench {

// If GLIBC_TUNABLES does not set glibc.malloc.hugetlb and ESTBENCH_NO_HUGE_PAGES is unset,
// re-executes /proc/self/exe with the same arguments and the heap tunables added.
// Returns (without re-executing) when that is not possible; never returns otherwise.
void reexec_with_huge_page_heap();

}  // namespace estbench
