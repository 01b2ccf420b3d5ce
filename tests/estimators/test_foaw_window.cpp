// FOAW window logic on its own (plugins/foaw_common): which window each method chooses on
// hand-made sequences, the band edge, and the incremental end-fit and best-fit against the
// plain ones, bit for bit.
#include "foaw_common/bestfit_window.hpp"
#include "foaw_common/endfit_window.hpp"
#include "foaw_common/sample_history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <cstdint>
#include <random>
#include <vector>

namespace estbench::foaw {
namespace {

constexpr double kPeriod_s = 0.0137;

// A window over newest-first values at regular or given steps back in time.
struct Window {
    std::vector<double> value, dt, inv_dt;
    Window(std::vector<double> newest_first, std::vector<double> steps_back)
        : value(std::move(newest_first)), dt(std::move(steps_back)), inv_dt(dt.size(), 0.0) {
        for (std::size_t j = 1; j < dt.size(); ++j) inv_dt[j] = 1.0 / dt[j];
    }
    explicit Window(std::vector<double> newest_first) : Window(newest_first, regular(newest_first.size())) {}
    static std::vector<double> regular(std::size_t n) {
        std::vector<double> dt(n);
        for (std::size_t j = 0; j < n; ++j) dt[j] = static_cast<double>(j) * kPeriod_s;
        return dt;
    }
    SeriesWindow view(std::size_t cap) const {
        return {value.data(), dt.data(), inv_dt.data(), std::min(cap, value.size() - 1)};
    }
};

// The newest-first window at sample k of an oldest-first sequence.
Window window_at(const std::vector<double>& sequence, std::size_t k) {
    std::vector<double> newest_first(sequence.rend() - static_cast<long>(k) - 1, sequence.rend());
    return Window(newest_first);
}

TEST(FoawWindow, MirroredRingReadsNewestFirstAcrossTheWrap) {
    MirroredRing ring(4);
    for (int i = 1; i <= 7; ++i) ring.push(i);
    const double* newest = ring.newest_first();
    EXPECT_EQ(newest[0], 7.0);
    EXPECT_EQ(newest[1], 6.0);
    EXPECT_EQ(newest[2], 5.0);
    EXPECT_EQ(newest[3], 4.0);
}

// A step from 0 to 1 between samples 9 and 10: from sample 11 on, the window holds exactly the
// samples on the upper level (k - 10 intervals, slope 0); at sample 10 only window 1 (the
// finite difference 1/T) exists that passes.
TEST(FoawWindow, StepBreaksEveryMethodsWindowAtTheStep) {
    std::vector<double> sequence(40, 0.0);
    for (std::size_t k = 10; k < sequence.size(); ++k) sequence[k] = 1.0;
    const std::size_t cap = 16;
    const double band = 0.1;
    for (std::size_t k = 10; k < sequence.size(); ++k) {
        const Window w = window_at(sequence, k);
        const std::uint32_t expected = k == 10 ? 1u : static_cast<std::uint32_t>(std::min<std::size_t>(k - 10, cap));
        const double slope = k == 10 ? 1.0 / kPeriod_s : 0.0;
        const WindowChoice choices[] = {
            endfit_plain(w.view(cap), band), endfit_incremental(w.view(cap), band),
            bestfit_plain(w.view(cap), BandTest::least_squares_line, band),
            bestfit_plain(w.view(cap), BandTest::anchored_at_newest, band)};
        for (const WindowChoice& c : choices) {
            EXPECT_EQ(c.intervals, expected) << "k = " << k;
            EXPECT_NEAR(c.slope, slope, 1e-9) << "k = " << k;
        }
    }
}

// A kink: flat at 0 up to sample 30, then rising by h per sample. At sample 30 + m the line
// through y_k and y_{k-m-p} misses the kink sample by m h p / (m + p), so end-fit's window is
// m + p with the largest p for which that is <= d (every p when m h <= d), capped at 16.
TEST(FoawWindow, EndFitWindowEndsWhereTheKinkLeavesTheBand) {
    const double h = 0.01, d = 0.0237;
    const std::size_t cap = 16, kink = 30;
    std::vector<double> sequence(80, 0.0);
    for (std::size_t k = kink + 1; k < sequence.size(); ++k)
        sequence[k] = static_cast<double>(k - kink) * h;
    for (std::size_t m = 1; m + kink < sequence.size(); ++m) {
        const double md = static_cast<double>(m);
        std::size_t expected = cap;
        if (md * h > d) {
            const double p_max = d * md / (md * h - d);
            ASSERT_GT(std::fabs(p_max - std::round(p_max)), 1e-6) << "too close to call, m = " << m;
            expected = std::min(cap, m + static_cast<std::size_t>(std::floor(p_max)));
        }
        const double slope = expected <= m ? h / kPeriod_s
                                           : md * h / (static_cast<double>(expected) * kPeriod_s);
        const Window w = window_at(sequence, kink + m);
        for (const WindowChoice& c : {endfit_plain(w.view(cap), d),
                                      endfit_incremental(w.view(cap), d)}) {
            EXPECT_EQ(c.intervals, expected) << "m = " << m;
            EXPECT_NEAR(c.slope, slope, 1e-12) << "m = " << m;
        }
    }
}

// The newest sample alone is off by delta = 0.05 with d = 0.026. The least-squares line over
// i+1 samples misses it by delta i(i-1)/((i+1)(i+2)): window 5 passes, 6 fails, slope delta/(7T).
// The line through it with the least-squares slope 6 delta/(T(i+1)(i+2)) misses sample 1 by
// delta (1 - 6/((i+1)(i+2))): window 2 passes, 3 fails, slope delta/(2T). End-fit: also
// window 2 (misses sample 1 by delta/2 = 0.025), slope delta/(2T).
TEST(FoawWindow, BestFitBandTestsDifferOnAnOutlierAtTheNewestSample) {
    const double delta = 0.05;
    std::vector<double> newest_first(20, 0.0);
    newest_first[0] = delta;
    const Window w(newest_first);
    const double band = 0.026;
    const WindowChoice ls = bestfit_plain(w.view(16), BandTest::least_squares_line, band);
    EXPECT_EQ(ls.intervals, 5u);
    EXPECT_NEAR(ls.slope, delta / (7 * kPeriod_s), 1e-12);
    const WindowChoice anchored = bestfit_plain(w.view(16), BandTest::anchored_at_newest, band);
    EXPECT_EQ(anchored.intervals, 2u);
    EXPECT_NEAR(anchored.slope, delta / (2 * kPeriod_s), 1e-12);
    for (const WindowChoice& c : {endfit_plain(w.view(16), band), endfit_incremental(w.view(16), band)}) {
        EXPECT_EQ(c.intervals, 2u);
        EXPECT_NEAR(c.slope, delta / (2 * kPeriod_s), 1e-12);
    }
}

// The band is inclusive, and a sample on its edge is decided exactly: dyadic numbers make the
// residual exactly d (passes) or one ulp more (fails), and the incremental algorithm hands
// that window to the plain test.
TEST(FoawWindow, BandEdgeIsInclusiveAndDecidedExactly) {
    const double d = 0.125;
    const std::vector<double> dt = {0.0, 0.25, 0.5};
    const double on_edge = 0.75 + d;  // line through 1.0 and 0.5 is 0.75 at the middle sample
    for (double middle : {on_edge, std::nextafter(on_edge, 2.0), std::nextafter(on_edge, 0.0)}) {
        const Window w({1.0, middle, 0.5}, dt);
        const std::uint32_t expected = middle <= on_edge ? 2u : 1u;
        EXPECT_EQ(endfit_plain(w.view(2), d).intervals, expected);
        const WindowChoice fast = endfit_incremental(w.view(2), d);
        EXPECT_EQ(fast.intervals, expected);
        EXPECT_EQ(fast.exact_checks, 1u);
    }
}

// Equation (17) of the seed paper, for equal steps.
TEST(FoawWindow, BestFitSlopeIsEquation17ForEqualSteps) {
    std::mt19937_64 rng(3);
    std::vector<double> newest_first(17);
    for (double& y : newest_first) y = static_cast<double>(rng() >> 11) * 0x1p-53;
    const Window w(newest_first);
    const WindowChoice c = bestfit_plain(w.view(16), BandTest::least_squares_line, 10.0);
    ASSERT_EQ(c.intervals, 16u);
    const double n = 16;
    double sum = 0.0, weighted = 0.0;
    for (std::size_t j = 0; j <= 16; ++j) {
        sum += newest_first[j];
        weighted += static_cast<double>(j) * newest_first[j];
    }
    const double eq17 = 6.0 * (n * sum - 2.0 * weighted) / (kPeriod_s * n * (n + 1) * (n + 2));
    EXPECT_NEAR(c.slope, eq17, 1e-12 * std::fabs(eq17) + 1e-12);
}

// Runs both end-fit algorithms at every sample of a sequence (values and times oldest-first)
// and counts the windows decided by the plain test inside the incremental one.
std::uint64_t expect_identical(const std::vector<double>& times, const std::vector<double>& values,
                               std::size_t cap, double d) {
    std::uint64_t exact_checks = 0;
    std::vector<double> newest_first, dt;
    for (std::size_t k = 1; k < values.size(); ++k) {
        const std::size_t n = std::min(k, cap);
        newest_first.assign(n + 1, 0.0);
        dt.assign(n + 1, 0.0);
        for (std::size_t j = 0; j <= n; ++j) {
            newest_first[j] = values[k - j];
            dt[j] = times[k] - times[k - j];
        }
        const Window w(newest_first, dt);
        const WindowChoice plain = endfit_plain(w.view(cap), d);
        const WindowChoice fast = endfit_incremental(w.view(cap), d);
        EXPECT_EQ(plain.intervals, fast.intervals) << "k = " << k;
        EXPECT_EQ(plain.slope, fast.slope) << "k = " << k;
        if (plain.intervals != fast.intervals) return exact_checks;
        exact_checks += fast.exact_checks;
    }
    return exact_checks;
}

// Encoder-like data: a random walk on a grid of 2^-12 rad with d = 2^-13 rad, times on a
// dyadic grid. Residuals land exactly on the band edge again and again: the case that
// interval arithmetic alone would get wrong.
TEST(FoawWindow, IncrementalEqualsPlainOnQuantizedData) {
    std::mt19937_64 rng(42);
    const std::size_t n = 40000;
    std::vector<double> times(n), values(n);
    long level = 1000;
    for (std::size_t k = 0; k < n; ++k) {
        times[k] = static_cast<double>(k) * 0x1p-7;
        level += static_cast<long>(rng() % 3) - 1;
        values[k] = static_cast<double>(level) * 0x1p-12;
    }
    const std::uint64_t checks = expect_identical(times, values, 16, 0x1p-13);
    EXPECT_GT(checks, 0u) << "the edge cases were never exercised";
    std::cout << "quantized: " << checks << " windows decided by the plain test\n";
}

TEST(FoawWindow, IncrementalEqualsPlainOnNoisyIrregularData) {
    std::mt19937_64 rng(7);
    auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
    const std::size_t n = 40000;
    std::vector<double> times(n), values(n);
    double t = 0.3;
    for (std::size_t k = 0; k < n; ++k) {
        t += 0.02 * (0.5 + uniform()) + (k % 997 == 0 ? 0.1 : 0.0);  // jitter and gaps
        times[k] = t;
        values[k] = 0.9 * std::sin(2.1 * t) + 0.3 * std::sin(7.0 * t) + 0.026 * (2 * uniform() - 1);
    }
    for (std::size_t cap : {16u, 64u}) {
        const std::uint64_t checks = expect_identical(times, values, cap, 0.026);
        std::cout << "noisy, cap " << cap << ": " << checks << " windows decided by the plain test\n";
    }
}

// What the incremental best-fit did beyond its plain windows, summed over a sequence: windows
// passed on the running bounds alone, windows that queried the hulls, and windows handed to the
// plain test.
struct BestFitPaths {
    std::uint64_t bound_passes = 0, hull_queries = 0, exact_checks = 0;
};

// Runs the plain and the incremental best-fit at every sample of a sequence (oldest-first), for
// both band tests, and counts the incremental one's paths.
BestFitPaths expect_bestfit_identical(const std::vector<double>& times,
                                      const std::vector<double>& values, std::size_t cap,
                                      double d) {
    BestFitPaths paths;
    BestFitScratch scratch;
    std::vector<double> newest_first, dt;
    for (std::size_t k = 1; k < values.size(); ++k) {
        const std::size_t n = std::min(k, cap);
        newest_first.assign(n + 1, 0.0);
        dt.assign(n + 1, 0.0);
        for (std::size_t j = 0; j <= n; ++j) {
            newest_first[j] = values[k - j];
            dt[j] = times[k] - times[k - j];
        }
        const Window w(newest_first, dt);
        for (BandTest test : {BandTest::least_squares_line, BandTest::anchored_at_newest}) {
            const WindowChoice plain = bestfit_plain(w.view(cap), test, d);
            // Hulls from window 2 on, and as the plugin runs it (plain up to window 16, with
            // AVX2 when the CPU has it, and with the baseline instructions).
            for (std::size_t plain_windows : {std::size_t{1}, kPlainWindows, kPlainWindows + 100}) {
              for (bool avx2 : {false, true}) {
                if (avx2 && !lanes::avx2_available()) continue;
                lanes::avx2_allowed = avx2;
                const WindowChoice fast =
                    bestfit_incremental(w.view(cap), test, d, scratch, plain_windows);
                lanes::avx2_allowed = true;
                EXPECT_EQ(plain.intervals, fast.intervals)
                    << "k = " << k << ", test " << int(test) << ", plain up to " << plain_windows;
                // Bit for bit (EXPECT_EQ on doubles is ==; the slope is never NaN here).
                EXPECT_EQ(plain.slope, fast.slope) << "k = " << k << ", test " << int(test);
                if (plain.intervals != fast.intervals) return paths;
                // Windows past the plain ones: every one that passed, and the one that failed.
                const std::size_t plain_last = std::min(n, plain_windows);
                const std::size_t beyond =
                    fast.intervals < plain_last || plain_last == n
                        ? 0
                        : fast.intervals - plain_last + (fast.intervals < n ? 1 : 0);
                paths.bound_passes += fast.bound_passes;
                paths.hull_queries += beyond - fast.bound_passes;
                paths.exact_checks += fast.exact_checks;
              }
            }
        }
    }
    return paths;
}

std::ostream& operator<<(std::ostream& out, const BestFitPaths& p) {
    return out << p.bound_passes << " windows passed on the bounds, " << p.hull_queries
               << " queried the hulls, " << p.exact_checks << " decided by the plain test";
}

// Every window of every method: the hulls' answer agrees with the plain test.
TEST(FoawWindow, BestFitIncrementalEqualsPlainOnNoisyJitteredGappedData) {
    std::mt19937_64 rng(11);
    auto uniform = [&] { return static_cast<double>(rng() >> 11) * 0x1p-53; };
    const std::size_t n = 6000;
    std::vector<double> times(n), values(n);
    double t = 1.7;
    for (std::size_t k = 0; k < n; ++k) {
        t += 0.001 * (0.6 + 0.8 * uniform()) + (k % 613 == 0 ? 0.05 : 0.0);  // jitter and gaps
        times[k] = t;
        values[k] = 2.5 * std::sin(3.1 * t) + 0.4 * std::sin(17.0 * t) + 0.026 * (2 * uniform() - 1);
    }
    for (std::size_t cap : {16u, 64u, 256u}) {
        const BestFitPaths paths = expect_bestfit_identical(times, values, cap, 0.026);
        std::cout << "best-fit, noisy, cap " << cap << ": " << paths << "\n";
        if (cap > kPlainWindows) {  // both ways past the plain windows, and the switches between
            EXPECT_GT(paths.bound_passes, 0u);
            EXPECT_GT(paths.hull_queries, 0u);
        }
    }
}

// Smooth noise-free data: the window points lie on a convex curve, so every point is a hull
// vertex and the queries search long chains; a tiny band makes the windows end anywhere.
TEST(FoawWindow, BestFitIncrementalEqualsPlainOnSmoothCurves) {
    const std::size_t n = 3000;
    std::vector<double> times(n), values(n);
    for (std::size_t k = 0; k < n; ++k) {
        times[k] = 0.25 + static_cast<double>(k) * 0.001;
        values[k] = -1.2 + 0.8 * times[k] * times[k] + 0.05 * std::cos(9.0 * times[k]);
    }
    for (double d : {1e-9, 1e-7, 1e-5})
        for (std::size_t cap : {16u, 256u}) {
            const BestFitPaths paths = expect_bestfit_identical(times, values, cap, d);
            std::cout << "best-fit, smooth, d = " << d << ", cap " << cap << ": " << paths << "\n";
            EXPECT_GT(paths.bound_passes, 0u);
            EXPECT_GT(paths.hull_queries, 0u);
        }
}

// Encoder-like data on dyadic grids: residuals land exactly on the band edge, which only the
// plain fallback can decide.
TEST(FoawWindow, BestFitIncrementalEqualsPlainOnQuantizedData) {
    std::mt19937_64 rng(42);
    const std::size_t n = 8000;
    std::vector<double> times(n), values(n);
    long level = 1000;
    for (std::size_t k = 0; k < n; ++k) {
        times[k] = static_cast<double>(k) * 0x1p-7;
        level += static_cast<long>(rng() % 3) - 1;
        values[k] = static_cast<double>(level) * 0x1p-12;
    }
    std::uint64_t checks = 0;
    for (std::size_t cap : {16u, 64u, 256u})
        checks += expect_bestfit_identical(times, values, cap, 0x1p-13).exact_checks;
    EXPECT_GT(checks, 0u) << "the edge cases were never exercised";
    std::cout << "best-fit, quantized: " << checks << " windows decided by the plain test\n";
    // Quantized steady motion (a ramp rounded to the grid): long windows, many ties.
    for (std::size_t k = 0; k < n; ++k)
        values[k] = std::round(0.37 * static_cast<double>(k)) * 0x1p-12;
    for (std::size_t cap : {16u, 256u}) expect_bestfit_identical(times, values, cap, 0x1p-13);
}

// A residual exactly on the band edge passes, one ulp beyond fails, and the incremental
// algorithm hands both to the plain test. Three samples 1, x, 0.5 at dt = 0, 0.25, 0.5: the
// middle one sits at the mean time, so the least-squares slope is 1 whatever x is, and the line
// through the newest sample misses it by exactly x - 0.75 (dyadic numbers, no rounding).
TEST(FoawWindow, BestFitBandEdgeIsDecidedByThePlainTest) {
    const double d = 0.125;
    const std::vector<double> dt = {0.0, 0.25, 0.5};
    const double on_edge = 0.75 + d;
    BestFitScratch scratch;
    for (double middle : {on_edge, std::nextafter(on_edge, 2.0)}) {
        const Window w({1.0, middle, 0.5}, dt);
        const WindowChoice plain = bestfit_plain(w.view(2), BandTest::anchored_at_newest, d);
        EXPECT_EQ(plain.intervals, middle <= on_edge ? 2u : 1u);
        const WindowChoice fast =
            bestfit_incremental(w.view(2), BandTest::anchored_at_newest, d, scratch, 1);
        EXPECT_EQ(fast.intervals, plain.intervals);
        EXPECT_EQ(fast.slope, plain.slope);
        EXPECT_EQ(fast.exact_checks, 1u);
    }
}

}  // namespace
}  // namespace estbench::foaw
