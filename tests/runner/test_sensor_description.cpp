// describe_sensor: what the runner tells an estimator about each kind of sensor model. The
// 1.0 fields keep their meaning (gaussian bound 3 sigma, no bound without noise); the 1.1
// fields carry the kind and the standard deviation of the noise alone.
#include "runner/sensor_description.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

TEST(SensorDescription, UniformNoiseHasStdBoundOverRootThree) {
    SensorModel sensor;
    sensor.noise = NoiseKind::uniform;
    sensor.noise_bound_rad = 0.026;
    sensor.quantization_step_rad = {0.001, 0.004};
    const SensorDescription d = describe_sensor(sensor);
    EXPECT_EQ(d.noise_kind, ESTBENCH_NOISE_UNIFORM);
    EXPECT_EQ(d.noise_bound_rad, 0.026);
    EXPECT_EQ(d.quantization_step_rad, 0.004);
    ASSERT_TRUE(d.noise_std_rad.has_value());
    EXPECT_DOUBLE_EQ(*d.noise_std_rad * *d.noise_std_rad * 3.0, 0.026 * 0.026);
}

TEST(SensorDescription, GaussianNoiseHasItsSigmaAndABoundOfThreeSigma) {
    SensorModel sensor;
    sensor.noise = NoiseKind::gaussian;
    sensor.noise_sigma_rad = 0.01;
    const SensorDescription d = describe_sensor(sensor);
    EXPECT_EQ(d.noise_kind, ESTBENCH_NOISE_GAUSSIAN);
    EXPECT_EQ(d.noise_std_rad, 0.01);
    EXPECT_NEAR(*d.noise_bound_rad, 0.03, 1e-17);
    EXPECT_FALSE(d.quantization_step_rad.has_value());
}

TEST(SensorDescription, NoNoiseIsKindNoneWithStdZeroAndNoBound) {
    SensorModel sensor;
    sensor.quantization_step_rad = {0.0005};
    const SensorDescription d = describe_sensor(sensor);
    EXPECT_EQ(d.noise_kind, ESTBENCH_NOISE_NONE);
    EXPECT_EQ(d.noise_std_rad, 0.0);
    EXPECT_FALSE(d.noise_bound_rad.has_value());
    EXPECT_EQ(d.quantization_step_rad, 0.0005);
}

}  // namespace
}  // namespace estbench
