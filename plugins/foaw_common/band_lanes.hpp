// Vector lanes for the FOAW window finders: four doubles in a 32-byte vector (GCC/Clang vector
// extensions: one AVX register where the caller is compiled for AVX2, two SSE2 halves
// otherwise), and the plain band tests of a window four samples per step. Each lane computes the plain test's residual by the same operations
// in the same order and compares |r| <= d as within_band() does (|r| by clearing the sign bit,
// as std::fabs; a NaN residual fails), so a window passes here exactly when it passes the plain
// loop. Unlike the loops, a window's residuals are all computed: no early exit inside a window
// (callers still stop at the first window that fails). Every function is inlined into its
// caller, so the baseline's and AVX's ways of passing 32-byte vectors never meet (compile
// with -Wno-psabi, and -ffp-contract=off).
#pragma once

#include "foaw_common/window_choice.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace estbench::foaw::lanes {

using Lanes = double __attribute__((vector_size(32)));
using Mask = std::int64_t __attribute__((vector_size(32)));  // all ones or 0 per lane

#define ESTBENCH_LANES_INLINE [[gnu::always_inline]] inline

// Code compiled for AVX2 beside the baseline: x86-64 with GCC or Clang.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define ESTBENCH_LANES_AVX2 1
#endif

ESTBENCH_LANES_INLINE Lanes load(const double* p) {
    Lanes v;
    std::memcpy(&v, p, sizeof v);
    return v;
}
ESTBENCH_LANES_INLINE void store(double* p, Lanes v) { std::memcpy(p, &v, sizeof v); }
ESTBENCH_LANES_INLINE Lanes splat(double x) { return Lanes{x, x, x, x}; }

// |v| in every lane (std::fabs: the sign bit cleared).
ESTBENCH_LANES_INLINE Lanes magnitude(Lanes v) {
    return reinterpret_cast<Lanes>(reinterpret_cast<Mask>(v) &
                                   Mask{INT64_MAX, INT64_MAX, INT64_MAX, INT64_MAX});
}

// All ones where |r| <= band.
ESTBENCH_LANES_INLINE Mask within(Lanes r, Lanes band) { return magnitude(r) <= band; }

ESTBENCH_LANES_INLINE bool all_set(Mask ok) { return ((ok[0] & ok[1]) & (ok[2] & ok[3])) != 0; }

// least_squares_line_passes (bestfit_window.hpp) with xi[j] = x_{k-j} - x_k given: every
// residual xi_j - (intercept - slope dt_j), j = 0..i, within the band.
ESTBENCH_LANES_INLINE bool least_squares_residuals_within(const double* xi, const double* dt,
                                                          double slope, double intercept,
                                                          std::size_t i, double band) {
    const Lanes s = splat(slope), a = splat(intercept), d = splat(band);
    Mask ok = {-1, -1, -1, -1};
    std::size_t j = 0;
    for (; j + 3 <= i; j += 4) ok &= within(load(xi + j) - (a - s * load(dt + j)), d);
    bool passes = all_set(ok);
    for (; j <= i; ++j) passes &= within_band(xi[j] - (intercept - slope * dt[j]), band);
    return passes;
}

// anchored_line_passes (window_choice.hpp): every anchored_residual, j = 1..intervals-1.
ESTBENCH_LANES_INLINE bool anchored_residuals_within(const double* value, const double* dt,
                                                     double slope, std::size_t intervals,
                                                     double band) {
    const double x_newest = value[0];
    const Lanes s = splat(slope), x = splat(x_newest), d = splat(band);
    Mask ok = {-1, -1, -1, -1};
    std::size_t j = 1;
    for (; j + 4 <= intervals; j += 4) ok &= within(load(value + j) - (x - s * load(dt + j)), d);
    bool passes = all_set(ok);
    for (; j < intervals; ++j)
        passes &= within_band(anchored_residual(x_newest, value[j], slope, dt[j]), band);
    return passes;
}

// out[i] = a[i] / b[i] for i = from..last, four per vector division.
ESTBENCH_LANES_INLINE void divide(const double* a, const double* b, double* out, std::size_t from,
                                  std::size_t last) {
    std::size_t i = from;
    for (; i + 3 <= last; i += 4) store(out + i, load(a + i) / load(b + i));
    for (; i <= last; ++i) out[i] = a[i] / b[i];
}

// Whether code compiled for AVX2 may run here (x86-64 with GCC or Clang; checked once), and a
// switch for the tests that compare it with the baseline (set before use; not thread-safe).
inline bool avx2_allowed = true;
inline bool avx2_available() {
#ifdef ESTBENCH_LANES_AVX2
    static const bool available = [] {
        __builtin_cpu_init();  // a plugin may get here before its constructors ran
        return __builtin_cpu_supports("avx2") != 0;
    }();
    return available;
#else
    return false;
#endif
}
inline bool use_avx2() { return avx2_allowed && avx2_available(); }

}  // namespace estbench::foaw::lanes
