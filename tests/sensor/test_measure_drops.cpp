// Dropped samples: absent from the log, counted by the next kept sample, with the burst-start
// probability and mean burst length the model declares.
//
// Expected statistics. At an instant outside a burst, a burst starts with probability p; its
// length is geometric with mean m. Before each kept sample lie B >= 0 back-to-back bursts with
// P(B = b) = p^b (1 - p). So the share of kept samples with missed_samples > 0 is P(B >= 1) = p,
// and the mean gap among those is m E[B] / P(B >= 1) = m / (1 - p).
#include "sensor/sensor_model.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

using testing::Sine;

struct GapStatistics {
    double kept = 0, with_gap = 0, gap_sum = 0, gap_sum2 = 0;
};

GapStatistics gap_statistics(const PositionLog& log) {
    GapStatistics s;
    for (std::uint32_t missed : log.missed_samples) {
        s.kept += 1;
        if (missed == 0) continue;
        s.with_gap += 1;
        s.gap_sum += missed;
        s.gap_sum2 += static_cast<double>(missed) * missed;
    }
    return s;
}

// Without jitter, a kept sample's time says exactly how many instants were skipped.
void expect_missed_counts_match_the_times(const PositionLog& log, double rate_hz) {
    double previous = -1.0;
    for (std::size_t k = 0; k < log.sample_count(); ++k) {
        const double index = std::round(log.time_s[k] * rate_hz);
        ASSERT_EQ(static_cast<double>(log.missed_samples[k]), index - previous - 1.0) << k;
        previous = index;
    }
}

class MeasureDrops : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(MeasureDrops, BurstStartsAndLengthsMatchTheModel) {
    const auto [p, m] = GetParam();
    const double rate = 1000.0;
    const KinematicSeries truth = testing::sine_truth({Sine{}}, rate, 300.0);
    SensorModel sensor;
    sensor.name = "lossy";
    sensor.drop_probability = p;
    sensor.drop_burst_mean_samples = m;
    const PositionLog log = measure(truth, sensor, rate, 17);
    expect_missed_counts_match_the_times(log, rate);

    const GapStatistics s = gap_statistics(log);
    const double share = s.with_gap / s.kept;
    EXPECT_NEAR(share, p, 5.0 * std::sqrt(p * (1 - p) / s.kept));
    const double mean_gap = s.gap_sum / s.with_gap;
    const double gap_sd = std::sqrt(s.gap_sum2 / s.with_gap - mean_gap * mean_gap);
    EXPECT_NEAR(mean_gap, m / (1 - p), 5.0 * gap_sd / std::sqrt(s.with_gap));
    // Every nominal instant is either kept or counted, except drops after the last kept one.
    const double counted = s.kept + s.gap_sum;
    EXPECT_LE(counted, static_cast<double>(truth.sample_count()));
    EXPECT_GT(counted, static_cast<double>(truth.sample_count()) - 200.0);
}

INSTANTIATE_TEST_SUITE_P(ProbabilityAndBurstMean, MeasureDrops,
                         ::testing::Values(std::make_pair(0.05, 3.0), std::make_pair(0.01, 1.0),
                                           std::make_pair(0.2, 1.5)));

TEST(MeasureDropsCounts, FirstSampleCountsTheDropsBeforeIt) {
    const KinematicSeries truth = testing::sine_truth({Sine{}}, 1000.0, 60.0);
    SensorModel sensor;
    sensor.drop_probability = 0.3;
    sensor.drop_burst_mean_samples = 4.0;
    bool saw_leading_drop = false;
    for (std::uint64_t seed = 1; seed <= 40 && !saw_leading_drop; ++seed) {
        const PositionLog log = measure(truth, sensor, 1000.0, seed);
        expect_missed_counts_match_the_times(log, 1000.0);
        saw_leading_drop = log.missed_samples.front() > 0;
    }
    EXPECT_TRUE(saw_leading_drop);
}

TEST(MeasureDropsCounts, NoDropProbabilityKeepsEverySample) {
    const KinematicSeries truth = testing::sine_truth({Sine{}}, 1000.0, 10.0);
    SensorModel sensor;
    sensor.drop_burst_mean_samples = 5.0;  // irrelevant without a probability
    const PositionLog log = measure(truth, sensor, 1000.0, 1);
    EXPECT_EQ(log.sample_count(), truth.sample_count());
    for (std::uint32_t missed : log.missed_samples) ASSERT_EQ(missed, 0u);
}

// Noise is drawn for dropped instants too: the kept samples carry the same values as without
// drops, so sensor variants differ only in what they set out to vary.
TEST(MeasureDropsCounts, DropsDoNotChangeTheKeptSamplesNoise) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 1000.0, 10.0);
    SensorModel clean;
    clean.noise = NoiseKind::gaussian;
    clean.noise_sigma_rad = 0.01;
    SensorModel lossy = clean;
    lossy.drop_probability = 0.1;
    lossy.drop_burst_mean_samples = 2.0;
    const PositionLog all = measure(truth, clean, 1000.0, 5);
    const PositionLog kept = measure(truth, lossy, 1000.0, 5);
    ASSERT_LT(kept.sample_count(), all.sample_count());
    for (std::size_t k = 0; k < kept.sample_count(); ++k) {
        const auto i = static_cast<std::size_t>(std::llround(kept.time_s[k] * 1000.0));
        for (std::size_t j = 0; j < 6; ++j)
            ASSERT_EQ(kept.position_rad.at(k, j), all.position_rad.at(i, j));
    }
}

}  // namespace
}  // namespace estbench
