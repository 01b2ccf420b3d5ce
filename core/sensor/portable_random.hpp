// Random numbers that are the same bits on every platform and standard library.
//
// std::mt19937_64 is specified exactly by the C++ standard, but std::uniform_real_distribution
// and std::normal_distribution are not (libstdc++, libc++ and MSVC give different numbers), and
// std::log is not required to be correctly rounded. So the distributions here are built from
// the engine's raw 64-bit outputs with IEEE basic operations only (+ - * / sqrt, which are exact
// to the last bit everywhere): uniform from the top 53 bits, Gaussian by Marsaglia's polar
// method with a logarithm of our own. Compiled with -ffp-contract=off (no FMA contraction).
#pragma once

#include <cstdint>
#include <random>

namespace estbench {

// Seed of an independent stream `stream` of the generator seeded by `seed` (SplitMix64 mixing:
// nearby seeds and stream numbers give unrelated engine states).
std::uint64_t stream_seed(std::uint64_t seed, std::uint64_t stream);

// Natural logarithm of x > 0 (finite, normal or subnormal), within ~1 ulp, from IEEE basic
// operations only. Returns NaN for x <= 0 or NaN, +inf for +inf.
double portable_log(double x);

class PortableRandom {
public:
    PortableRandom(std::uint64_t seed, std::uint64_t stream) : engine_(stream_seed(seed, stream)) {}

    std::uint64_t next_bits() { return engine_(); }
    // Uniform on [0, 1): k * 2^-53, k uniform on 0 .. 2^53 - 1.
    double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
    // Uniform on [-1, 1): exact multiples of 2^-52.
    double uniform_symmetric() { return 2.0 * uniform01() - 1.0; }
    // Standard normal (Marsaglia polar method). Each accepted pair gives two values; the second
    // is returned by the next call.
    double standard_normal();

private:
    std::mt19937_64 engine_;
    bool has_spare_ = false;
    double spare_ = 0.0;
};

}  // namespace estbench
