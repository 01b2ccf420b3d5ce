// Repeated stale readings (`repeats`): a delivered sample that carries the previous delivered
// sample's positions bit for bit, at its own instant and stamp, in runs with the declared start
// probability and mean length.
//
// Expected statistics. The repeat process steps once per delivered sample after the first
// (burst_process.hpp): at a step outside a run, a run starts with probability p and lasts L
// steps, L geometric on 1, 2, ... with mean m (E[L^2] = 2 m^2 - m). Cut the steps into cycles
// at every step where no run is under way: with probability 1 - p a cycle is one fresh sample
// (length T = 1, repeats R = 0), with probability p it is a run (T = R = L). By the
// renewal-reward theorem the long-run fraction of repeated samples is
//     pi = E[R] / E[T] = p m / (1 - p + p m)          (m = 1: pi = p),
// and over N steps its standard deviation is sqrt(Var(R - pi T) / (N E[T])) with
//     Var(R - pi T) = (1 - p) pi^2 + p (1 - pi)^2 (2 m^2 - m)
// (m = 1: sqrt(p (1 - p) / N), the binomial one). Back-to-back runs merge: a maximal stretch
// of repeats holds a geometric number of runs, mean 1 / (1 - p), so its mean length is
// m / (1 - p) (as the drops' gaps, test_measure_drops.cpp).
#include "sensor/sensor_model.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstring>
#include <tuple>

namespace estbench {
namespace {

using testing::Sine;

// Row i of a and row k of b hold the same bits on every joint.
bool same_row(const PositionLog& a, std::size_t i, const PositionLog& b, std::size_t k) {
    return std::memcmp(a.position_rad.row_data(i), b.position_rad.row_data(k),
                       a.joint_count() * sizeof(double)) == 0;
}

// Noise on a fine grid: two fresh readings of six joints never agree by chance.
SensorModel noisy_sensor() {
    SensorModel sensor;
    sensor.name = "noisy";
    sensor.noise = NoiseKind::gaussian;
    sensor.noise_sigma_rad = 1e-3;
    sensor.quantization_step_rad = {1e-6};
    return sensor;
}

SensorModel with_repeats(SensorModel sensor, double p, double m) {
    sensor.repeat_probability = p;
    sensor.repeat_burst_mean_samples = m;
    return sensor;
}

// Which rows of `stale` are repeats: those that differ from the same seed's log without
// repeats (every other draw is the same, so a row either is the fresh one or a repeat).
std::vector<bool> repeated_rows(const PositionLog& stale, const PositionLog& fresh) {
    std::vector<bool> repeated(stale.sample_count());
    for (std::size_t k = 0; k < stale.sample_count(); ++k) repeated[k] = !same_row(stale, k, fresh, k);
    return repeated;
}

TEST(MeasureRepeats, ARepeatedRowIsThePreviousDeliveredRowBitForBit) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 10000.0, 20.0);
    SensorModel lossy = noisy_sensor();
    lossy.drop_probability = 0.05;
    lossy.drop_burst_mean_samples = 2.0;
    lossy.timestamp_jitter_s = 1e-4;
    const PositionLog fresh = measure(truth, lossy, 1000.0, 3);
    const PositionLog stale = measure(truth, with_repeats(lossy, 0.1, 2.0), 1000.0, 3);
    // Repeats draw from their own stream: instants, drops and every fresh value are unchanged.
    ASSERT_EQ(stale.time_s, fresh.time_s);
    ASSERT_EQ(stale.missed_samples, fresh.missed_samples);
    ASSERT_TRUE(same_row(stale, 0, fresh, 0));
    std::size_t repeats = 0, after_a_drop = 0, in_long_runs = 0;
    for (std::size_t k = 1; k < stale.sample_count(); ++k) {
        if (same_row(stale, k, fresh, k)) continue;
        ASSERT_TRUE(same_row(stale, k, stale, k - 1)) << k;  // the previous delivered row
        ++repeats;
        // After a drop: the row delivered before the gap, not the lost instant's reading.
        after_a_drop += stale.missed_samples[k] > 0;
        in_long_runs += !same_row(stale, k - 1, fresh, k - 1);
    }
    EXPECT_GT(repeats, 1000u);
    EXPECT_GT(after_a_drop, 10u);
    EXPECT_GT(in_long_runs, 500u);  // a run of two or more repeats the same row throughout
}

TEST(MeasureRepeats, StampsStillAdvanceAndStayTheSamplesOwn) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 10000.0, 10.0);
    SensorModel stamped = noisy_sensor();
    stamped.jitter_fraction_of_period = 0.2;
    stamped.stamp.error_bound_s = 5e-4;
    const PositionLog fresh = measure(truth, stamped, 1000.0, 8);
    const PositionLog stale = measure(truth, with_repeats(stamped, 0.3, 3.0), 1000.0, 8);
    ASSERT_EQ(stale.sample_count(), fresh.sample_count());
    for (std::size_t k = 1; k < stale.sample_count(); ++k) {
        ASSERT_GT(stale.time_s[k], stale.time_s[k - 1]) << k;
        ASSERT_GT(stale.sample_time_s[k], stale.sample_time_s[k - 1]) << k;
    }
    // A repeated row keeps its own stamp and its own true instant, the one it is scored at.
    EXPECT_EQ(stale.time_s, fresh.time_s);
    EXPECT_EQ(stale.sample_time_s, fresh.sample_time_s);
    std::size_t repeats = 0;
    for (bool repeated : repeated_rows(stale, fresh)) repeats += repeated;
    EXPECT_GT(repeats, 2000u);
}

TEST(MeasureRepeats, ZeroProbabilityMeasuresTheLogWithoutTheKey) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 10000.0, 5.0);
    SensorModel base = noisy_sensor();
    base.drop_probability = 0.02;
    base.stamp.error_bound_s = 1e-4;
    const std::string without = testing::log_bytes(measure(truth, base, 1000.0, 5));
    EXPECT_EQ(testing::log_bytes(measure(truth, with_repeats(base, 0.0, 4.0), 1000.0, 5)), without);
    const SensorModel from_yaml = parse_sensor_model(
        YAML::Load("{noise: {kind: gaussian, sigma_rad: 1.0e-3}, quantization: {step_rad: 1.0e-6},"
                   " drops: {probability: 0.02}, stamp: {error_s: 1.0e-4},"
                   " repeats: {probability: 0, burst_mean_samples: 4}}"),
        "s.yaml");
    EXPECT_EQ(testing::log_bytes(measure(truth, from_yaml, 1000.0, 5)), without);
}

TEST(MeasureRepeats, TheFirstDeliveredSampleIsNeverARepeat) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 1000.0, 2.0);
    SensorModel lossy = noisy_sensor();
    lossy.drop_probability = 0.3;
    lossy.drop_burst_mean_samples = 4.0;
    bool saw_leading_drop = false;
    std::size_t second_repeated = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        const PositionLog fresh = measure(truth, lossy, 1000.0, seed);
        const PositionLog stale = measure(truth, with_repeats(lossy, 0.9, 5.0), 1000.0, seed);
        ASSERT_TRUE(same_row(stale, 0, fresh, 0)) << seed;
        saw_leading_drop = saw_leading_drop || stale.missed_samples.front() > 0;
        second_repeated += same_row(stale, 1, stale, 0);
    }
    EXPECT_TRUE(saw_leading_drop);
    EXPECT_GT(second_repeated, 30u);  // p = 0.9: the second delivered sample mostly repeats
}

TEST(MeasureRepeats, TheSameSeedGivesTheSameBytesAnotherSeedOthers) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 10000.0, 5.0);
    const SensorModel sensor = with_repeats(noisy_sensor(), 0.06, 2.0);
    const std::string first = testing::log_bytes(measure(truth, sensor, 1000.0, 21));
    EXPECT_EQ(testing::log_bytes(measure(truth, sensor, 1000.0, 21)), first);
    measure(truth, sensor, 500.0, 4);  // no state is carried from one measurement to the next
    EXPECT_EQ(testing::log_bytes(measure(truth, sensor, 1000.0, 21)), first);
    // The repeat stream depends on the seed: the same fresh values, other rows repeated.
    const PositionLog other = measure(truth, sensor, 1000.0, 22);
    const PositionLog fresh = measure(truth, noisy_sensor(), 1000.0, 22);
    const PositionLog first_fresh = measure(truth, noisy_sensor(), 1000.0, 21);
    const PositionLog first_log = measure(truth, sensor, 1000.0, 21);
    EXPECT_NE(repeated_rows(other, fresh), repeated_rows(first_log, first_fresh));
}

// (repeat probability p, burst mean m, drop probability): the fraction and the stretches are
// over delivered samples, so drops change neither.
class MeasureRepeatStatistics : public ::testing::TestWithParam<std::tuple<double, double, double>> {};

TEST_P(MeasureRepeatStatistics, FractionAndRunLengthsMatchTheModel) {
    const auto [p, m, drop_p] = GetParam();
    const double rate = 1000.0;
    const KinematicSeries truth = testing::sine_truth({Sine{}}, rate, 300.0);
    SensorModel sensor;
    sensor.noise = NoiseKind::gaussian;
    sensor.noise_sigma_rad = 1e-3;
    sensor.drop_probability = drop_p;
    const PositionLog fresh = measure(truth, sensor, rate, 29);
    const PositionLog stale = measure(truth, with_repeats(sensor, p, m), rate, 29);
    const std::vector<bool> repeated = repeated_rows(stale, fresh);
    ASSERT_FALSE(repeated.front());

    // Fraction over the N steps (every delivered sample after the first).
    double n = 0, repeats = 0, stretches = 0, stretch_sum = 0, stretch_sum2 = 0, run = 0;
    for (std::size_t k = 1; k < repeated.size(); ++k) {
        ASSERT_TRUE(!repeated[k] || same_row(stale, k, stale, k - 1)) << k;
        n += 1;
        repeats += repeated[k];
        if (repeated[k]) {
            run += 1;
        } else if (run > 0) {
            stretches += 1;
            stretch_sum += run;
            stretch_sum2 += run * run;
            run = 0;
        }
    }
    const double pi = p * m / (1.0 - p + p * m);
    const double cycle_variance = (1.0 - p) * pi * pi + p * (1.0 - pi) * (1.0 - pi) * (2.0 * m * m - m);
    const double fraction_sd = std::sqrt(cycle_variance / (n * (1.0 - p + p * m)));
    EXPECT_NEAR(repeats / n, pi, 5.0 * fraction_sd) << "expected fraction " << pi;

    // Maximal stretches of repeats: mean m / (1 - p) (the burst mean m, runs merged).
    const double mean_stretch = stretch_sum / stretches;
    const double stretch_sd = std::sqrt(stretch_sum2 / stretches - mean_stretch * mean_stretch);
    EXPECT_NEAR(mean_stretch, m / (1.0 - p), 5.0 * stretch_sd / std::sqrt(stretches) + 1e-12);
    // The burst mean itself, recovered from the stretches.
    EXPECT_NEAR(mean_stretch * (1.0 - p), m, 5.0 * (1.0 - p) * stretch_sd / std::sqrt(stretches) + 1e-12);
}

INSTANTIATE_TEST_SUITE_P(ProbabilityBurstMeanAndDrops, MeasureRepeatStatistics,
                         ::testing::Values(std::make_tuple(0.061, 1.0, 0.0),
                                           std::make_tuple(0.05, 3.0, 0.0),
                                           std::make_tuple(0.2, 1.5, 0.1)));

}  // namespace
}  // namespace estbench
