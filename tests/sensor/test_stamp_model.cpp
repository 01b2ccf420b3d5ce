// The stamp model: stamps apart from the sampling instants, checked against closed forms of
// what they do to a finite difference.
#include "sensor/sample_instants.hpp"
#include "sensor/sensor_model.hpp"
#include "sensor/stamp_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

// q = slope * t on one joint, reported at 10 kHz for duration_s.
KinematicSeries ramp_truth(double slope_rad_s, double duration_s) {
    KinematicSeries truth;
    truth.joint_names = {"q1"};
    truth.position_rad.joint_count = truth.velocity_rad_s.joint_count = truth.acceleration_rad_s2.joint_count = 1;
    const auto reports = static_cast<std::size_t>(std::llround(duration_s * 1e4)) + 1;
    for (std::size_t i = 0; i < reports; ++i) {
        const double t = static_cast<double>(i) / 1e4;
        truth.time_s.push_back(t);
        truth.position_rad.data.push_back(slope_rad_s * t);
        truth.velocity_rad_s.data.push_back(slope_rad_s);
        truth.acceleration_rad_s2.data.push_back(0.0);
    }
    return truth;
}

TEST(StampModel, WithoutAStampModelTheLogHasNoSeparateInstants) {
    const PositionLog log = measure(ramp_truth(0.5, 1.0), SensorModel{}, 100.0, 1);
    EXPECT_TRUE(log.sample_time_s.empty());
}

// Receipt after a constant delay d: every stamp is instant + d, and a finite difference of a
// ramp is exact (the delay cancels), while the position is d * slope behind its stamp.
TEST(StampModel, AConstantTransportDelayShiftsEveryStampAndCancelsInADifference) {
    SensorModel sensor;
    sensor.stamp.at = StampSource::receipt;
    sensor.stamp.delay_s = 0.003;
    const double slope = 0.5;
    const PositionLog log = measure(ramp_truth(slope, 1.0), sensor, 100.0, 7);
    ASSERT_EQ(log.sample_time_s.size(), log.time_s.size());
    for (std::size_t k = 0; k < log.time_s.size(); ++k) {
        EXPECT_NEAR(log.time_s[k] - log.sample_time_s[k], 0.003, 1e-15);
        EXPECT_NEAR(log.position_rad.at(k, 0) - slope * log.time_s[k], -slope * 0.003, 1e-12);
    }
    for (std::size_t k = 1; k < log.time_s.size(); ++k) {
        const double fd = (log.position_rad.at(k, 0) - log.position_rad.at(k - 1, 0)) /
                          (log.time_s[k] - log.time_s[k - 1]);
        EXPECT_NEAR(fd, slope, 1e-9);
    }
}

// A stamp error uniform on [-e, e] (independent per sample): the finite difference of a ramp
// is slope * h / (h + e_k - e_(k-1)); for e << h its relative RMS error is
// sqrt(E[(e_k - e_(k-1))^2]) / h = sqrt(2 e^2 / 3) / h.
TEST(StampModel, AStampErrorGivesTheFiniteDifferenceItsClosedFormError) {
    SensorModel sensor;
    sensor.stamp.error_bound_s = 1e-4;  // h = 0.01 s: e / h = 0.01
    const double slope = 2.0, h = 0.01, e = 1e-4;
    const PositionLog log = measure(ramp_truth(slope, 60.0), sensor, 100.0, 3);
    double squared = 0.0, largest_offset = 0.0;
    std::size_t n = 0;
    for (std::size_t k = 1; k < log.time_s.size(); ++k) {
        const double dt = log.time_s[k] - log.time_s[k - 1];
        const double fd = (log.position_rad.at(k, 0) - log.position_rad.at(k - 1, 0)) / dt;
        // Exactly slope * h / dt: the positions are the truth at the true instants.
        EXPECT_NEAR(fd, slope * h / dt, 1e-9);
        squared += (fd - slope) * (fd - slope);
        largest_offset = std::max(largest_offset, std::abs(log.time_s[k] - log.sample_time_s[k]));
        ++n;
    }
    const double expected_rms = slope * std::sqrt(2.0 * e * e / 3.0) / h;
    EXPECT_NEAR(std::sqrt(squared / static_cast<double>(n)), expected_rms, 0.03 * expected_rms);
    EXPECT_LE(largest_offset, e);
    EXPECT_GT(largest_offset, 0.99 * e);
}

// Bunching: held messages arrive with the first message after them, then get stamps spaced by
// min_spacing_s; first in, first out.
TEST(StampModel, HeldMessagesArriveInABunchWithTheNextOne) {
    StampModel model;
    model.at = StampSource::receipt;
    model.delay_s = 0.002;
    const std::vector<double> instants{0.0, 0.01, 0.02, 0.03, 0.04};
    std::vector<StampDraws> draws(5);
    draws[1].held = draws[2].held = true;
    const std::vector<double> stamps = stamp_times(model, instants, draws);
    EXPECT_DOUBLE_EQ(stamps[0], 0.002);
    EXPECT_DOUBLE_EQ(stamps[1], 0.032);
    EXPECT_DOUBLE_EQ(stamps[2], 0.032 + 1e-6);
    EXPECT_DOUBLE_EQ(stamps[3], 0.032 + 2e-6);
    EXPECT_DOUBLE_EQ(stamps[4], 0.042);
}

// A transport-delay spread r: stamps - instants lie in [d, d + r] and are first in, first out.
TEST(StampModel, ASpreadDelayStaysInItsRangeAndInOrder) {
    SensorModel sensor;
    sensor.stamp.at = StampSource::receipt;
    sensor.stamp.delay_s = 0.001;
    sensor.stamp.delay_spread_s = 0.02;  // twice the period: messages overtake, FIFO keeps order
    const PositionLog log = measure(ramp_truth(1.0, 2.0), sensor, 100.0, 5);
    for (std::size_t k = 0; k < log.time_s.size(); ++k) {
        EXPECT_GE(log.time_s[k] - log.sample_time_s[k], 0.001 - 1e-12);
        EXPECT_LE(log.time_s[k] - log.sample_time_s[k], 0.021 + 1e-5);
        if (k > 0) EXPECT_GT(log.time_s[k], log.time_s[k - 1]);
    }
}

TEST(StampModel, ScoringMovesEstimatesToTheTrueInstants) {
    PositionLog log;
    log.time_s = {0.1, 0.2, 0.3};
    log.sample_time_s = {0.09, 0.19, 0.31};
    KinematicSeries estimates;
    estimates.time_s = {0.1, 0.2};
    move_estimates_to_sample_instants(estimates, log);
    EXPECT_EQ(estimates.time_s, (std::vector<double>{0.09, 0.19}));
    estimates.time_s = {0.1, 0.25};
    EXPECT_THROW(move_estimates_to_sample_instants(estimates, log), std::invalid_argument);
}

TEST(StampModel, TheSameSeedGivesTheSameStampsAndTheStampsLeaveOtherDrawsAlone) {
    SensorModel noisy;
    noisy.noise = NoiseKind::uniform;
    noisy.noise_bound_rad = 0.01;
    SensorModel stamped = noisy;
    stamped.stamp.error_bound_s = 1e-3;
    const KinematicSeries truth = ramp_truth(1.0, 1.0);
    const PositionLog a = measure(truth, stamped, 1000.0, 11), b = measure(truth, stamped, 1000.0, 11);
    EXPECT_EQ(a.time_s, b.time_s);
    const PositionLog plain = measure(truth, noisy, 1000.0, 11);
    EXPECT_EQ(a.position_rad.data, plain.position_rad.data);
    EXPECT_EQ(a.sample_time_s, plain.time_s);
}

}  // namespace
}  // namespace estbench
