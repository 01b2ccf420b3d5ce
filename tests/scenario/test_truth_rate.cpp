// The dense truth rate is a whole multiple of the sampling rate.
#include "scenario/truth_rate.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace estbench {
namespace {

TEST(TruthRate, SmallestMultipleAtLeastTheMinimum) {
    EXPECT_EQ(dense_truth_rate_hz(50.0), 10000.0);
    EXPECT_EQ(dense_truth_rate_hz(100.0), 10000.0);
    EXPECT_EQ(dense_truth_rate_hz(1000.0), 10000.0);
    EXPECT_EQ(dense_truth_rate_hz(3000.0), 12000.0);
    EXPECT_EQ(dense_truth_rate_hz(333.0), 31 * 333.0);
    EXPECT_EQ(dense_truth_rate_hz(10000.0), 10000.0);
    EXPECT_EQ(dense_truth_rate_hz(25000.0), 25000.0);
    EXPECT_EQ(dense_truth_rate_hz(50.0, 1000.0), 1000.0);
}

TEST(TruthRate, EverySampleInstantIsAReportTime) {
    for (double rate_hz : {50.0, 70.0, 333.0, 3000.0}) {
        const double truth_hz = dense_truth_rate_hz(rate_hz);
        const double ratio = truth_hz / rate_hz;
        EXPECT_EQ(ratio, std::round(ratio)) << rate_hz;
    }
}

TEST(TruthRate, RefusesNonsense) {
    EXPECT_THROW(dense_truth_rate_hz(0.0), std::invalid_argument);
    EXPECT_THROW(dense_truth_rate_hz(-5.0), std::invalid_argument);
    EXPECT_THROW(dense_truth_rate_hz(NAN), std::invalid_argument);
}

}  // namespace
}  // namespace estbench
