// CPU-cost summaries on hand-made duration vectors with known percentiles.
#include "scoring/cpu_cost.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace estbench {
namespace {

TEST(CpuCost, PercentilesInterpolateBetweenOrderStatistics) {
    std::vector<double> durations;
    for (int i = 1; i <= 100; ++i) durations.push_back(i);
    std::shuffle(durations.begin(), durations.end(), std::mt19937_64(3));
    const CpuCostSummary s = summarize_cpu_cost(durations, 6);
    EXPECT_EQ(s.update_count, 100u);
    EXPECT_EQ(s.joint_count, 6u);
    EXPECT_DOUBLE_EQ(s.median_ns_per_update, 50.5);  // between the 50th and 51st
    EXPECT_DOUBLE_EQ(s.p99_ns_per_update, 99.01);    // h = 99 * 0.99 = 98.01
    EXPECT_EQ(s.max_ns_per_update, 100.0);
    EXPECT_DOUBLE_EQ(s.median_ns_per_joint_sample, 50.5 / 6);
    EXPECT_DOUBLE_EQ(s.p99_ns_per_joint_sample, 99.01 / 6);
    EXPECT_DOUBLE_EQ(s.max_ns_per_joint_sample, 100.0 / 6);
}

TEST(CpuCost, SmallAndIntegerInputs) {
    const std::vector<double> one = {120.0};
    const CpuCostSummary single = summarize_cpu_cost(one, 1);
    EXPECT_EQ(single.median_ns_per_update, 120.0);
    EXPECT_EQ(single.p99_ns_per_update, 120.0);
    EXPECT_EQ(single.max_ns_per_update, 120.0);

    const std::vector<std::int64_t> ticks = {300, 100, 200, 400};  // steady_clock nanoseconds
    const CpuCostSummary s = summarize_cpu_cost(ticks, 2);
    EXPECT_DOUBLE_EQ(s.median_ns_per_update, 250.0);
    EXPECT_DOUBLE_EQ(s.p99_ns_per_update, 397.0);  // h = 3 * 0.99 = 2.97
    EXPECT_EQ(s.max_ns_per_joint_sample, 200.0);

    // A single slow update shows in the maximum and p99, not in the median.
    std::vector<double> spiky(1000, 50.0);
    spiky[500] = 10000.0;
    const CpuCostSummary spike = summarize_cpu_cost(spiky, 1);
    EXPECT_EQ(spike.median_ns_per_update, 50.0);
    EXPECT_EQ(spike.p99_ns_per_update, 50.0);
    EXPECT_EQ(spike.max_ns_per_update, 10000.0);

    const CpuCostSummary empty = summarize_cpu_cost(std::span<const double>{}, 6);
    EXPECT_EQ(empty.update_count, 0u);
    EXPECT_TRUE(std::isnan(empty.median_ns_per_update));
    EXPECT_TRUE(std::isnan(empty.max_ns_per_joint_sample));
}

TEST(CpuCost, PercentileFunctionAndBadInputs) {
    const std::vector<double> x = {4.0, 1.0, 3.0, 2.0};
    EXPECT_EQ(percentile(x, 0.0), 1.0);
    EXPECT_EQ(percentile(x, 100.0), 4.0);
    EXPECT_DOUBLE_EQ(percentile(x, 25.0), 1.75);
    EXPECT_TRUE(std::isnan(percentile(std::span<const double>{}, 50.0)));
    EXPECT_THROW(percentile(x, 101.0), std::invalid_argument);
    EXPECT_THROW(percentile(x, -1.0), std::invalid_argument);
    EXPECT_THROW(summarize_cpu_cost(x, 0), std::invalid_argument);
    const std::vector<double> negative = {1.0, -2.0};
    EXPECT_THROW(summarize_cpu_cost(negative, 1), std::invalid_argument);
    const std::vector<double> nan = {1.0, std::nan("")};
    EXPECT_THROW(summarize_cpu_cost(nan, 1), std::invalid_argument);
    EXPECT_THROW(percentile(nan, 50.0), std::invalid_argument);
}

// The selection the summary uses gives what a full sort gives, on ties and on any order.
TEST(CpuCost, SelectionEqualsASortedCopy) {
    std::mt19937_64 rng(3);
    for (std::size_t n : {1u, 2u, 3u, 99u, 100u, 101u, 1000u, 4097u}) {
        std::vector<double> values(n);
        for (double& v : values) v = static_cast<double>(rng() % 50);  // many ties
        std::vector<double> sorted = values;
        std::sort(sorted.begin(), sorted.end());
        for (double p : {0.0, 1.0, 50.0, 63.7, 99.0, 100.0}) {
            const double h = static_cast<double>(n - 1) * p / 100.0;
            const auto below = static_cast<std::size_t>(std::floor(h));
            const double expected =
                below + 1 >= n ? sorted[below]
                               : sorted[below] + (h - static_cast<double>(below)) *
                                                     (sorted[below + 1] - sorted[below]);
            EXPECT_EQ(percentile(values, p), expected) << "n = " << n << ", p = " << p;
        }
        const CpuCostSummary s = summarize_cpu_cost(values, 1);
        EXPECT_EQ(s.median_ns_per_update, percentile(sorted, 50.0));
        EXPECT_EQ(s.p99_ns_per_update, percentile(sorted, 99.0));
        EXPECT_EQ(s.max_ns_per_update, sorted.back());
    }
}

}  // namespace
}  // namespace estbench
