// Means with Student-t 95 % intervals, medians, maxima: hand-computed values.
#include "results/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace estbench {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Statistics, MeanAndStudentTInterval) {
    // 1..5: mean 3, s = sqrt(2.5), t(0.975, 4) = 2.7764451, half width = t s / sqrt(5).
    const MeanWithInterval m = mean_with_ci95({1, 2, 3, 4, 5});
    EXPECT_DOUBLE_EQ(m.mean, 3.0);
    EXPECT_NEAR(m.ci95, 2.7764451052 * std::sqrt(2.5) / std::sqrt(5.0), 1e-9);
    EXPECT_EQ(m.count, 5u);
    // Two values 0 and 2: s = sqrt(2), t(0.975, 1) = 12.7062047.
    EXPECT_NEAR(mean_with_ci95({0, 2}).ci95, 12.7062047362 * std::sqrt(2.0) / std::sqrt(2.0), 1e-8);
}

TEST(Statistics, NonFiniteValuesAreLeftOut) {
    const MeanWithInterval m = mean_with_ci95({1, kNaN, 3, INFINITY});
    EXPECT_DOUBLE_EQ(m.mean, 2.0);
    EXPECT_EQ(m.count, 2u);
    const MeanWithInterval one = mean_with_ci95({4});
    EXPECT_DOUBLE_EQ(one.mean, 4.0);
    EXPECT_TRUE(std::isnan(one.ci95));
    const MeanWithInterval none = mean_with_ci95({kNaN});
    EXPECT_TRUE(std::isnan(none.mean));
    EXPECT_EQ(none.count, 0u);
}

TEST(Statistics, MedianAndMax) {
    EXPECT_DOUBLE_EQ(median_of({5, 1, 3}), 3.0);
    EXPECT_DOUBLE_EQ(median_of({4, 1, 3, 2}), 2.5);
    EXPECT_DOUBLE_EQ(median_of({kNaN, 7}), 7.0);
    EXPECT_TRUE(std::isnan(median_of({})));
    EXPECT_DOUBLE_EQ(max_of({1, 9, kNaN, 3}), 9.0);
    EXPECT_TRUE(std::isnan(max_of({kNaN})));
}

}  // namespace
}  // namespace estbench
