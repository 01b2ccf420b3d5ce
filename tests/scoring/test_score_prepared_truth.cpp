// score_estimates with a prepared ScoringTruth (built once, as a matrix cell does for all its
// runs) gives the very same scores, bit for bit, as with the raw truth, for several estimate
// series scored one after another against the one prepared truth.
#include "scoring/scores.hpp"
#include "scoring/scoring_truth.hpp"
#include "scoring/synthetic_estimates.hpp"
#include "sensor/portable_random.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

namespace estbench {
namespace {

using testing::Sine;

// Equal bits, so that NaN equals NaN and -0 differs from 0.
void expect_same(double a, double b, const char* what) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a), std::bit_cast<std::uint64_t>(b)) << what;
}

TEST(ScorePreparedTruth, SharedPreparedTruthGivesTheSameScoresAsTheRawTruth) {
    const std::vector<Sine> sines = testing::six_sines();
    const KinematicSeries truth = testing::sine_truth(sines, 10000.0, 10.55);
    const ScoringTruth prepared(truth);
    PortableRandom random(7, 0);
    for (double rate : {50.0, 1000.0, 10000.0}) {
        const std::vector<double> times = testing::sample_times(rate, 10.55);
        std::vector<double> noise(times.size() * sines.size());
        for (double& n : noise) n = 0.01 * random.standard_normal();
        const KinematicSeries estimates = testing::synthetic_estimates(
            times, sines.size(),
            [&](std::size_t j, std::size_t k, double t) {
                return sines[j].at(t - 0.013, 1) + noise[k * sines.size() + j];
            },
            [&](std::size_t j, std::size_t k, double t) {
                return sines[j].at(t - 0.02, 2) + 10.0 * noise[k * sines.size() + j];
            });
        const auto raw = score_estimates(truth, estimates, {});
        const auto shared = score_estimates(prepared, estimates, {});
        ASSERT_EQ(raw.size(), shared.size());
        for (std::size_t j = 0; j < raw.size(); ++j) {
            expect_same(raw[j].vel_rmse, shared[j].vel_rmse, "vel_rmse");
            expect_same(raw[j].acc_rmse, shared[j].acc_rmse, "acc_rmse");
            expect_same(raw[j].vel_max_abs, shared[j].vel_max_abs, "vel_max_abs");
            expect_same(raw[j].vel_delay_s, shared[j].vel_delay_s, "vel_delay_s");
            expect_same(raw[j].acc_delay_s, shared[j].acc_delay_s, "acc_delay_s");
            expect_same(raw[j].vel_jitter, shared[j].vel_jitter, "vel_jitter");
            expect_same(raw[j].acc_jitter, shared[j].acc_jitter, "acc_jitter");
            EXPECT_NEAR(shared[j].vel_delay_s, 0.013, 1e-3) << "joint " << j << " at " << rate;
        }
    }
}

// The joint-major copy the delay search reads holds the row-major series' values exactly.
TEST(ScorePreparedTruth, ColumnsAndIntervalsHoldTheSeriesValues) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 1000.0, 0.5);
    const ScoringTruth prepared(truth);
    const JointMatrix* matrices[] = {&truth.position_rad, &truth.velocity_rad_s,
                                     &truth.acceleration_rad_s2};
    const std::size_t reports = truth.time_s.size();
    for (std::size_t j = 0; j < prepared.joint_count(); ++j) {
        for (int r = 0; r < 3; ++r)
            for (std::size_t i = 0; i < reports; ++i) {
                expect_same(prepared.column(j, r)[i], matrices[r]->at(i, j), "column");
                expect_same(prepared.knot(j, i, r), matrices[r]->at(i, j), "knot");
            }
        for (std::size_t i = 0; i + 1 < reports; ++i) {
            const IntervalData d = prepared.interval(j, i);
            expect_same(d.q, truth.position_rad.at(i, j), "q");
            expect_same(d.q_difference, truth.position_rad.at(i + 1, j) - truth.position_rad.at(i, j),
                        "q difference");
            expect_same(d.v0, truth.velocity_rad_s.at(i, j), "v0");
            expect_same(d.a0, truth.acceleration_rad_s2.at(i, j), "a0");
            expect_same(d.v1, truth.velocity_rad_s.at(i + 1, j), "v1");
            expect_same(d.a1, truth.acceleration_rad_s2.at(i + 1, j), "a1");
        }
    }
}

}  // namespace
}  // namespace estbench
