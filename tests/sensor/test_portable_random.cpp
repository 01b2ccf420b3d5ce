// The sensor's random numbers: the standard engine, our logarithm, and distributions whose
// moments match, built only from operations that give the same bits everywhere.
#include "sensor/portable_random.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace estbench {
namespace {

TEST(PortableRandom, EngineIsTheStandardsMersenneTwister) {
    // [rand.predef]: the 10000th output of a default-constructed std::mt19937_64.
    std::mt19937_64 engine;
    engine.discard(9999);
    EXPECT_EQ(engine(), 9981545732273789042ull);
}

TEST(PortableRandom, LogarithmAgreesWithTheLibraryToAnUlpOrTwo) {
    std::vector<double> xs = {1.0,
                              2.0,
                              0.5,
                              0.7071067811865476,
                              1.4142135623730951,
                              std::numeric_limits<double>::min(),
                              std::numeric_limits<double>::denorm_min(),
                              std::numeric_limits<double>::max(),
                              1e-300,
                              1e300,
                              1.0 + 1e-15,
                              1.0 - 1e-16};
    PortableRandom random(3, 0);
    for (int i = 0; i < 100000; ++i) xs.push_back(random.uniform01() + 0x1.0p-60);
    for (int i = 0; i < 1000; ++i) xs.push_back(std::ldexp(1.0 + random.uniform01(), i - 500));
    for (double x : xs) {
        const double expected = std::log(x);
        EXPECT_NEAR(portable_log(x), expected, 4e-16 * std::abs(expected) + 2e-16) << x;
    }
    EXPECT_EQ(portable_log(1.0), 0.0);
    EXPECT_TRUE(std::isnan(portable_log(0.0)));
    EXPECT_TRUE(std::isnan(portable_log(-1.0)));
    EXPECT_TRUE(std::isnan(portable_log(std::numeric_limits<double>::quiet_NaN())));
    EXPECT_EQ(portable_log(std::numeric_limits<double>::infinity()),
              std::numeric_limits<double>::infinity());
}

TEST(PortableRandom, UniformStaysInItsInterval) {
    PortableRandom random(11, 4);
    double low = 1.0, high = -1.0;
    for (int i = 0; i < 200000; ++i) {
        const double u = random.uniform01();
        ASSERT_GE(u, 0.0);
        ASSERT_LT(u, 1.0);
        const double v = random.uniform_symmetric();
        ASSERT_GE(v, -1.0);
        ASSERT_LT(v, 1.0);
        ASSERT_EQ(std::ldexp(v, 52), std::floor(std::ldexp(v, 52)));  // a multiple of 2^-52
        low = std::min(low, v);
        high = std::max(high, v);
    }
    EXPECT_LT(low, -0.9999);
    EXPECT_GT(high, 0.9999);
}

TEST(PortableRandom, NormalHasZeroMeanUnitVarianceAndGaussianTails) {
    PortableRandom random(5, 1);
    const int n = 400000;
    double sum = 0, sum2 = 0, sum4 = 0;
    int within_1 = 0, within_3 = 0;
    for (int i = 0; i < n; ++i) {
        const double x = random.standard_normal();
        sum += x;
        sum2 += x * x;
        sum4 += x * x * x * x;
        within_1 += std::abs(x) <= 1.0;
        within_3 += std::abs(x) <= 3.0;
    }
    // Tolerances: 5 standard errors for n draws.
    EXPECT_NEAR(sum / n, 0.0, 5.0 / std::sqrt(n));
    EXPECT_NEAR(sum2 / n, 1.0, 5.0 * std::sqrt(2.0 / n));
    EXPECT_NEAR(sum4 / n, 3.0, 5.0 * std::sqrt(96.0 / n));  // Var(x^4) = 105 - 9
    const double p1 = 0.682689492137, p3 = 0.997300203937;
    EXPECT_NEAR(within_1 / double(n), p1, 5.0 * std::sqrt(p1 * (1 - p1) / n));
    EXPECT_NEAR(within_3 / double(n), p3, 5.0 * std::sqrt(p3 * (1 - p3) / n));
}

TEST(PortableRandom, StreamsAreDistinctAndSeedsReproduce) {
    std::set<std::uint64_t> seeds;
    for (std::uint64_t seed = 0; seed < 100; ++seed)
        for (std::uint64_t stream = 0; stream < 40; ++stream)
            seeds.insert(stream_seed(seed, stream));
    EXPECT_EQ(seeds.size(), 4000u);

    PortableRandom a(9, 2), b(9, 2), c(9, 3), d(10, 2);
    int same_c = 0, same_d = 0;
    for (int i = 0; i < 1000; ++i) {
        const std::uint64_t x = a.next_bits();
        EXPECT_EQ(x, b.next_bits());
        same_c += x == c.next_bits();
        same_d += x == d.next_bits();
    }
    EXPECT_EQ(same_c, 0);
    EXPECT_EQ(same_d, 0);
}

// Golden values recorded on Debian 12 x86-64 (GCC 12, glibc 2.36). They only use the standard
// engine and IEEE basic operations, so every conforming platform must give these exact bits;
// a difference means the sensor's noise is no longer portable.
TEST(PortableRandom, GoldenValuesArePortable) {
    PortableRandom random(2024, 16);
    EXPECT_EQ(random.next_bits(), 13144366383134533150ull);
    EXPECT_EQ(random.uniform01(), 0x1.fd189b128a67cp-3);
    EXPECT_EQ(random.standard_normal(), -0x1.a67ee677fc081p+0);
    EXPECT_EQ(random.standard_normal(), 0x1.a09fd473e2fbp+0);
}

}  // namespace
}  // namespace estbench
