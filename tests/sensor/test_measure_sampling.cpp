// Where the sensor samples: on the truth's report times when the rate divides the truth's,
// between them (interpolated) with jitter or when asked, and with jittered timestamps that stay
// within their bound and in order.
#include "sensor/sensor_model.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace estbench {
namespace {

using testing::Sine;

TEST(MeasureSampling, WithoutJitterSamplesFallExactlyOnReportTimes) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 10000.0, 2.0);
    for (double rate : {50.0, 100.0, 500.0, 1000.0, 10000.0}) {
        const PositionLog log = measure(truth, SensorModel{}, rate, 1);
        const auto stride = static_cast<std::size_t>(std::llround(10000.0 / rate));
        ASSERT_EQ(log.sample_count(), (truth.sample_count() - 1) / stride + 1) << rate;
        ASSERT_EQ(log.joint_count(), 6u);
        EXPECT_EQ(log.joint_names, truth.joint_names);
        for (std::size_t k = 0; k < log.sample_count(); ++k) {
            const std::size_t i = k * stride;
            ASSERT_EQ(log.time_s[k], truth.time_s[i]) << rate << " Hz, sample " << k;
            ASSERT_EQ(log.missed_samples[k], 0u);
            for (std::size_t j = 0; j < 6; ++j)
                ASSERT_EQ(log.position_rad.at(k, j), truth.position_rad.at(i, j));
        }
    }
}

TEST(MeasureSampling, ARateThatDoesNotDivideTheTruthRateIsAnErrorUnlessInterpolated) {
    const Sine sine{1.0, 1.0, 0.2, 0.1};
    const KinematicSeries truth = testing::sine_truth({sine}, 10000.0, 2.0);
    SensorModel sensor;
    sensor.name = "plain";
    try {
        measure(truth, sensor, 3000.0, 1);
        FAIL() << "expected an error";
    } catch (const SensorModelError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("not a truth report time"), std::string::npos) << message;
        EXPECT_NE(message.find("interpolate_truth"), std::string::npos) << message;
    }
    sensor.interpolate_truth = true;
    const PositionLog log = measure(truth, sensor, 3000.0, 1);
    ASSERT_EQ(log.sample_count(), 6001u);
    double max_error = 0.0;
    for (std::size_t k = 0; k < log.sample_count(); ++k) {
        EXPECT_EQ(log.time_s[k], static_cast<double>(k) / 3000.0);
        max_error =
            std::max(max_error, std::abs(log.position_rad.at(k, 0) - sine.at(log.time_s[k])));
    }
    EXPECT_LT(max_error, 1e-12);
}

TEST(MeasureSampling, JitteredInstantsStayWithinTheirBoundInOrderAndAreInterpolated) {
    const std::vector<Sine> sines = testing::six_sines();
    const KinematicSeries truth = testing::sine_truth(sines, 10000.0, 20.0);
    SensorModel sensor;
    sensor.name = "jittery";
    const double rate = 1000.0, period = 1.0 / rate;
    sensor.timestamp_jitter_s = 0.4 * period;
    const PositionLog log = measure(truth, sensor, rate, 42);
    // The nominal instants 0 and 20 s lie within the jitter of the truth's ends: not sampled.
    ASSERT_EQ(log.sample_count(), 19999u);
    double sum2 = 0.0, max_error = 0.0;
    for (std::size_t k = 0; k < log.sample_count(); ++k) {
        const double nominal = static_cast<double>(k + 1) / rate;
        const double offset = log.time_s[k] - nominal;
        ASSERT_LE(std::abs(offset), sensor.timestamp_jitter_s) << k;
        if (k > 0) ASSERT_GT(log.time_s[k], log.time_s[k - 1]);
        sum2 += offset * offset;
        for (std::size_t j = 0; j < 6; ++j)
            max_error = std::max(max_error,
                                 std::abs(log.position_rad.at(k, j) - sines[j].at(log.time_s[k])));
    }
    // Uniform on [-j, j]: variance j^2/3, standard error of the mean square j^2 sqrt(4/45 / n).
    const double n = static_cast<double>(log.sample_count());
    const double j2 = sensor.timestamp_jitter_s * sensor.timestamp_jitter_s;
    EXPECT_NEAR(sum2 / n, j2 / 3.0, 5.0 * j2 * std::sqrt(4.0 / 45.0 / n));
    // The interpolation error between 10 kHz reports is far below any sensor noise.
    EXPECT_LT(max_error, 1e-12);
}

TEST(MeasureSampling, JitterMustStayBelowHalfThePeriod) {
    const KinematicSeries truth = testing::sine_truth({Sine{}}, 1000.0, 1.0);
    SensorModel sensor;
    sensor.name = "too_much";
    sensor.timestamp_jitter_s = 0.005;
    EXPECT_NO_THROW(measure(truth, sensor, 99.0, 1));
    try {
        measure(truth, sensor, 100.0, 1);
        FAIL() << "expected an error";
    } catch (const SensorModelError& e) {
        EXPECT_NE(std::string(e.what()).find("half the sample period"), std::string::npos)
            << e.what();
    }
}

TEST(MeasureSampling, RejectsBadRatesAndTruths) {
    const KinematicSeries truth = testing::sine_truth({Sine{}}, 1000.0, 1.0);
    for (double rate : {0.0, -5.0, std::nan(""), std::numeric_limits<double>::infinity()})
        EXPECT_THROW(measure(truth, SensorModel{}, rate, 1), SensorModelError) << rate;
    EXPECT_THROW(measure(testing::sine_truth({Sine{}}, 1000.0, 0.0), SensorModel{}, 1000.0, 1),
                 SensorModelError);
    KinematicSeries no_joints;
    no_joints.time_s = {0.0, 1.0};
    EXPECT_THROW(measure(no_joints, SensorModel{}, 1.0, 1), SensorModelError);
    SensorModel per_joint;
    per_joint.quantization_step_rad = {1e-3, 1e-3};  // two steps for one joint
    EXPECT_THROW(measure(truth, per_joint, 100.0, 1), SensorModelError);
}

}  // namespace
}  // namespace estbench
