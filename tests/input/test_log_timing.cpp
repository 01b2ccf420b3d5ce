// median_time_step_s: the nominal period of regular, jittered and gappy logs.
#include "input/log_timing.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

PositionLog log_at(std::vector<double> times) {
    PositionLog log;
    log.position_rad.joint_count = 1;
    log.position_rad.data.assign(times.size(), 0.0);
    log.missed_samples.assign(times.size(), 0);
    log.time_s = std::move(times);
    return log;
}

TEST(MedianTimeStep, IsTheStepOfARegularLog) {
    EXPECT_EQ(median_time_step_s(log_at({0, 0.25, 0.5, 0.75})), 0.25);
}

TEST(MedianTimeStep, IgnoresAMinorityOfGaps) {
    EXPECT_EQ(median_time_step_s(log_at({0, 0.25, 0.5, 1.5, 1.75, 2.0})), 0.25);
}

TEST(MedianTimeStep, AveragesTheTwoMiddleStepsOfAnEvenCount) {
    EXPECT_EQ(median_time_step_s(log_at({0, 1, 3, 6, 10})), 2.5);  // steps 1 2 3 4
}

TEST(MedianTimeStep, IsThePeriodALogWasWrittenWithNotOneStepsRoundingError) {
    // Steps of a log written at 0.02 s: 0.14 - 0.12 is 0.020000000000000018 in binary and
    // 0.12 - 0.1 is 0.01999999999999999; the median of these is one of them, not 0.02.
    ASSERT_NE(0.14 - 0.12, 0.02);
    EXPECT_EQ(median_time_step_s(log_at({0.1, 0.12, 0.14, 0.16, 0.18, 0.2})), 0.02);
    EXPECT_EQ(median_time_step_s(log_at({0, 1e-4, 2e-4, 3e-4})), 1e-4);
    // A minute into a 10 kHz log the steps are off in the 11th digit; still 1e-4.
    std::vector<double> late;
    for (int k = 599990; k <= 600000; ++k) late.push_back(k / 10000.0);
    EXPECT_EQ(median_time_step_s(log_at(late)), 1e-4);
}

TEST(MedianTimeStep, KeepsEveryDigitTheTimesResolve) {
    // A step of 0.0123456789012 s near t = 1 s: the times resolve 13 digits of it, so all 12
    // digits written survive, and the difference's own rounding error does not.
    ASSERT_NE((1.0 + 0.0123456789012) - 1.0, 0.0123456789012);
    EXPECT_EQ(median_time_step_s(log_at({1.0, 1.0 + 0.0123456789012})), 0.0123456789012);
}

TEST(MedianTimeStep, IsUnknownBelowTwoSamples) {
    EXPECT_FALSE(median_time_step_s(log_at({})));
    EXPECT_FALSE(median_time_step_s(log_at({1.0})));
    EXPECT_EQ(median_time_step_s(log_at({1.0, 1.5})), 0.5);
}

}  // namespace
}  // namespace estbench
