// Sinusoid and chirp phase laws: closed-form phases and exact derivatives.
#include "trajectory/phase_law.hpp"
#include "trajectory/trajectory_error.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

constexpr double kPi = 3.141592653589793;

TEST(PhaseLaw, ConstantFrequency) {
    const PhaseLaw law = constant_phase_law(0.25, 0.3);
    const ScalarMotion phi = law.evaluate(2.0);
    EXPECT_DOUBLE_EQ(phi.position, 0.3 + 2 * kPi * 0.25 * 2.0);
    EXPECT_DOUBLE_EQ(phi.velocity, 2 * kPi * 0.25);
    EXPECT_EQ(phi.acceleration, 0.0);
}

TEST(PhaseLaw, LinearChirpSweepsFromStartToEndFrequency) {
    const PhaseLaw law = chirp_phase_law(FrequencySweep::linear, 0.1, 2.1, 10.0, 0.0);
    EXPECT_DOUBLE_EQ(law.frequency_hz(0.0), 0.1);
    EXPECT_DOUBLE_EQ(law.frequency_hz(10.0), 2.1);
    EXPECT_DOUBLE_EQ(law.frequency_hz(5.0), 1.1);
    // The phase is 2 pi times the mean frequency times the time: 2 pi * 1.1 * 10.
    EXPECT_NEAR(law.evaluate(10.0).position, 2 * kPi * 11.0, 1e-12);
    EXPECT_DOUBLE_EQ(law.evaluate(3.0).acceleration, 2 * kPi * 0.2);
}

TEST(PhaseLaw, ExponentialChirpMultipliesFrequencyByAConstantRatio) {
    const PhaseLaw law = chirp_phase_law(FrequencySweep::exponential, 0.2, 1.8, 8.0, 0.5);
    EXPECT_NEAR(law.frequency_hz(0.0), 0.2, 1e-15);
    EXPECT_NEAR(law.frequency_hz(8.0), 1.8, 1e-14);
    EXPECT_NEAR(law.frequency_hz(4.0), 0.6, 1e-14);  // geometric mean of 0.2 and 1.8
    // Phase gained over the sweep: 2 pi f0 T (k - 1) / ln k with k = 9.
    EXPECT_NEAR(law.evaluate(8.0).position - 0.5, 2 * kPi * 0.2 * 8.0 * 8.0 / std::log(9.0), 1e-12);
    EXPECT_DOUBLE_EQ(law.evaluate(0.0).position, 0.5);
}

TEST(PhaseLaw, DerivativesAgreeWithCentralDifferences) {
    const double h = 1e-5;
    for (FrequencySweep sweep : {FrequencySweep::linear, FrequencySweep::exponential}) {
        const PhaseLaw law = chirp_phase_law(sweep, 0.3, 2.5, 6.0, 1.0);
        for (double t_s : {0.2, 1.7, 3.1, 5.9}) {
            const ScalarMotion phi = law.evaluate(t_s);
            const ScalarMotion before = law.evaluate(t_s - h);
            const ScalarMotion after = law.evaluate(t_s + h);
            EXPECT_NEAR(phi.velocity, (after.position - before.position) / (2 * h), 1e-7);
            EXPECT_NEAR(phi.acceleration, (after.velocity - before.velocity) / (2 * h), 1e-7);
        }
    }
}

TEST(PhaseLaw, ExponentialWithEqualFrequenciesIsASinusoid) {
    const PhaseLaw law = chirp_phase_law(FrequencySweep::exponential, 0.5, 0.5, 4.0, 0.0);
    EXPECT_DOUBLE_EQ(law.evaluate(3.0).position, 2 * kPi * 0.5 * 3.0);
    EXPECT_EQ(law.evaluate(3.0).acceleration, 0.0);
}

TEST(PhaseLaw, RefusesImpossibleSweeps) {
    EXPECT_THROW(constant_phase_law(-1.0, 0.0), TrajectoryError);
    EXPECT_THROW(chirp_phase_law(FrequencySweep::linear, 0.1, 1.0, 0.0, 0.0), TrajectoryError);
    EXPECT_THROW(chirp_phase_law(FrequencySweep::exponential, 0.0, 1.0, 5.0, 0.0), TrajectoryError);
}

}  // namespace
}  // namespace estbench
