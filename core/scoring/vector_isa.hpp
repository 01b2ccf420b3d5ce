// Which vector instructions the scoring's hot loop (the delay search's sweeps on a report grid)
// runs: AVX2 where the CPU has it (x86-64 with GCC or Clang, checked once), the x86-64 baseline
// otherwise. The results are the same to the bit either way: every lane does the scalar code's
// operations in its order, and nothing is fused into multiply-adds. The tests compare the two.
#pragma once

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ESTBENCH_SCORING_AVX2 1
#endif

namespace estbench {

bool avx2_available();
// AVX2 available and not forbidden.
bool use_avx2();
// Allows or forbids AVX2 (for the tests); returns the previous setting. Not thread-safe.
bool allow_avx2(bool allowed);

}  // namespace estbench
