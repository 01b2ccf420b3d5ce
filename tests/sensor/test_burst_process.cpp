// The burst process shared by drops, repeats and stamp bunching: bursts start with the declared
// probability at a step outside a burst, and last a geometric number of steps with the declared
// mean.
//
// Expected statistics. Steps outside a burst are Bernoulli trials: a burst starts with
// probability p, so over S such steps the starts number p S, standard deviation
// sqrt(S p (1 - p)). A burst's length L is geometric on 1, 2, ... with P(L = l) =
// (1 - 1/m)^(l - 1) / m: mean m, variance m^2 - m.
#include "sensor/burst_process.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

namespace estbench {
namespace {

class BurstProcessStatistics : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(BurstProcessStatistics, StartsAndLengthsMatchTheDeclaredProbabilityAndMean) {
    const auto [p, m] = GetParam();
    BurstProcess bursts(p, m, 41, 6);
    const std::size_t steps = 1'000'000;
    std::size_t in_burst = 0, outside_decisions = 0;
    for (std::size_t i = 0; i < steps; ++i) {
        // A step is a trial when no burst runs on into it: it stays outside a burst, or starts
        // one (then bursts_started() grows).
        const std::uint64_t before = bursts.bursts_started();
        const bool inside = bursts.next();
        const bool started = bursts.bursts_started() > before;
        if (!inside || started) ++outside_decisions;
        in_burst += inside;
    }
    const double starts = static_cast<double>(bursts.bursts_started());
    const double decisions = static_cast<double>(outside_decisions);
    EXPECT_NEAR(starts / decisions, p, 5.0 * std::sqrt(p * (1.0 - p) / decisions));
    // The last burst may be cut short by the end: one burst in tens of thousands.
    const double mean_length = static_cast<double>(in_burst) / starts;
    EXPECT_NEAR(mean_length, m, 5.0 * std::sqrt(m * m - m) / std::sqrt(starts) + 1e-12);
}

INSTANTIATE_TEST_SUITE_P(ProbabilityAndMean, BurstProcessStatistics,
                         ::testing::Values(std::make_pair(0.05, 3.0), std::make_pair(0.061, 1.0),
                                           std::make_pair(0.2, 1.5)));

TEST(BurstProcess, MeanOneGivesBurstsOfOneStep) {
    BurstProcess bursts(0.3, 1.0, 7, 6);
    std::size_t inside = 0;
    for (int i = 0; i < 10000; ++i) inside += bursts.next();
    EXPECT_GT(inside, 0u);
    EXPECT_EQ(inside, bursts.bursts_started());
}

TEST(BurstProcess, ZeroProbabilityNeverStartsABurst) {
    BurstProcess bursts(0.0, 5.0, 7, 6);
    for (int i = 0; i < 10000; ++i) ASSERT_FALSE(bursts.next());
    EXPECT_EQ(bursts.bursts_started(), 0u);
}

TEST(BurstProcess, TheSameSeedAndStreamGiveTheSameBursts) {
    BurstProcess a(0.1, 2.5, 3, 6), b(0.1, 2.5, 3, 6), c(0.1, 2.5, 3, 2);
    bool differs = false;
    for (int i = 0; i < 10000; ++i) {
        const bool x = a.next(), z = c.next();
        ASSERT_EQ(x, b.next()) << i;
        differs = differs || x != z;
    }
    EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace estbench
