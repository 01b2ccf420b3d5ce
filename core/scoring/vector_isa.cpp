#include "scoring/vector_isa.hpp"

namespace estbench {

namespace {
bool g_avx2_allowed = true;
}  // namespace

bool avx2_available() {
#ifdef ESTBENCH_SCORING_AVX2
    static const bool available = __builtin_cpu_supports("avx2") != 0;
    return available;
#else
    return false;
#endif
}

bool use_avx2() { return g_avx2_allowed && avx2_available(); }

bool allow_avx2(bool allowed) {
    const bool before = g_avx2_allowed;
    g_avx2_allowed = allowed;
    return before;
}

}  // namespace estbench
