// The sensor's noise and quantization: uniform noise within its bound with variance d^2/3,
// Gaussian noise with variance sigma^2, and every quantized value on the encoder grid.
#include "sensor/sensor_model.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace estbench {
namespace {

using testing::Sine;

// Six joints at rest at q = 0 for 20 s at 1 kHz: the measured values are the noise itself.
KinematicSeries resting_truth() {
    return testing::sine_truth(std::vector<Sine>(6, Sine{0.0, 1.0, 0.0, 0.0}), 1000.0, 20.0);
}

struct Moments {
    double n = 0, mean = 0, variance = 0, kurtosis = 0;
};

Moments moments(const std::vector<double>& x) {
    Moments m;
    m.n = static_cast<double>(x.size());
    for (double v : x) m.mean += v / m.n;
    double m2 = 0, m4 = 0;
    for (double v : x) {
        const double d = v - m.mean;
        m2 += d * d / m.n;
        m4 += d * d * d * d / m.n;
    }
    m.variance = m2;
    m.kurtosis = m4 / (m2 * m2);
    return m;
}

TEST(MeasureNoise, UniformNoiseStaysWithinItsBoundWithVarianceDSquaredOverThree) {
    SensorModel sensor;
    sensor.name = "paper";
    sensor.noise = NoiseKind::uniform;
    sensor.noise_bound_rad = 0.026;
    const PositionLog log = measure(resting_truth(), sensor, 1000.0, 7);
    const double d = sensor.noise_bound_rad;
    for (double v : log.position_rad.data) ASSERT_LE(std::abs(v), d);
    const Moments all = moments(log.position_rad.data);
    // 5 standard errors: Var(x) = d^2/3, Var(x^2) = d^4/5 - d^4/9 = 4 d^4/45.
    EXPECT_NEAR(all.mean, 0.0, 5.0 * d / std::sqrt(3.0 * all.n));
    EXPECT_NEAR(all.variance, d * d / 3.0, 5.0 * d * d * std::sqrt(4.0 / 45.0 / all.n));
    for (std::size_t j = 0; j < 6; ++j) {
        const Moments joint = moments(log.position_rad.column(j));
        EXPECT_NEAR(joint.variance, d * d / 3.0, 5.0 * d * d * std::sqrt(4.0 / 45.0 / joint.n));
    }
    // Joints draw from independent streams: their noise is uncorrelated.
    const std::vector<double> a = log.position_rad.column(0), b = log.position_rad.column(1);
    double ab = 0;
    for (std::size_t k = 0; k < a.size(); ++k) ab += a[k] * b[k];
    const double correlation = ab / static_cast<double>(a.size()) / (d * d / 3.0);
    EXPECT_NEAR(correlation, 0.0, 5.0 / std::sqrt(static_cast<double>(a.size())));
}

TEST(MeasureNoise, GaussianNoiseHasVarianceSigmaSquared) {
    SensorModel sensor;
    sensor.name = "gauss";
    sensor.noise = NoiseKind::gaussian;
    sensor.noise_sigma_rad = 0.01;
    const PositionLog log = measure(resting_truth(), sensor, 1000.0, 8);
    const double s2 = sensor.noise_sigma_rad * sensor.noise_sigma_rad;
    const Moments all = moments(log.position_rad.data);
    EXPECT_NEAR(all.mean, 0.0, 5.0 * sensor.noise_sigma_rad / std::sqrt(all.n));
    EXPECT_NEAR(all.variance, s2, 5.0 * s2 * std::sqrt(2.0 / all.n));
    EXPECT_NEAR(all.kurtosis, 3.0, 5.0 * std::sqrt(24.0 / all.n));
    double within = 0;
    for (double v : log.position_rad.data) within += std::abs(v) <= sensor.noise_sigma_rad;
    const double p = 0.682689492137;
    EXPECT_NEAR(within / all.n, p, 5.0 * std::sqrt(p * (1 - p) / all.n));
}

// value / step is an integer to 1e-9 relative: the value is on the grid.
void expect_on_grid(double value, double step) {
    const double counts = value / step;
    ASSERT_LE(std::abs(counts - std::round(counts)), 1e-9 * std::max(1.0, std::abs(counts)))
        << value << " / " << step;
}

TEST(MeasureNoise, QuantizationToTheJacoEncodersLandsOnEachJointsGrid) {
    const std::vector<Sine> sines = testing::six_sines();
    const KinematicSeries truth = testing::sine_truth(sines, 10000.0, 3.0);
    SensorModel sensor;
    sensor.name = "jaco2_encoders";
    for (double counts : {3686400.0, 3686400.0, 3686400.0, 2534400.0, 2534400.0, 2534400.0})
        sensor.quantization_step_rad.push_back(2.0 * std::numbers::pi / counts);
    const PositionLog log = measure(truth, sensor, 1000.0, 1);
    for (std::size_t k = 0; k < log.sample_count(); ++k)
        for (std::size_t j = 0; j < 6; ++j) {
            const double step = sensor.quantization_step_rad[j];
            const double value = log.position_rad.at(k, j);
            expect_on_grid(value, step);
            // Round to nearest: within half a step of the truth.
            ASSERT_LE(std::abs(value - sines[j].at(log.time_s[k])), 0.5 * step * (1 + 1e-9));
        }
}

TEST(MeasureNoise, NoiseComesBeforeQuantizationSoValuesStayOnTheGrid) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 1000.0, 5.0);
    SensorModel sensor;
    sensor.name = "noisy_coarse_encoder";
    sensor.noise = NoiseKind::uniform;
    sensor.noise_bound_rad = 0.026;
    sensor.quantization_step_rad = {1e-3};  // one step for every joint
    const PositionLog log = measure(truth, sensor, 100.0, 3);
    std::size_t distinct_from_truth_grid = 0;
    for (std::size_t k = 0; k < log.sample_count(); ++k)
        for (std::size_t j = 0; j < 6; ++j) {
            const double value = log.position_rad.at(k, j);
            expect_on_grid(value, 1e-3);
            const double truth_on_grid = 1e-3 * std::round(truth.position_rad.at(k * 10, j) / 1e-3);
            distinct_from_truth_grid += value != truth_on_grid;
            ASSERT_LE(std::abs(value - truth.position_rad.at(k * 10, j)), 0.026 + 0.5e-3 + 1e-12);
        }
    EXPECT_GT(distinct_from_truth_grid, log.sample_count() * 5);  // the noise shows through
}

TEST(MeasureNoise, ANoiselessUnquantizedSensorReportsTheTruth) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 1000.0, 1.0);
    SensorModel sensor;
    sensor.noise = NoiseKind::uniform;
    sensor.noise_bound_rad = 0.0;
    const PositionLog log = measure(truth, sensor, 1000.0, 3);
    EXPECT_EQ(log.position_rad.data, truth.position_rad.data);
}

}  // namespace
}  // namespace estbench
