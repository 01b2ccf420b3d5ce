// Delay and jitter: a known shift gives that delay; finite differences and least-squares slopes
// give their textbook delays; the search agrees with a brute-force scan.
//
// Every test signal is a sine per joint, and the delay window (estimates whose shifted times
// stay inside the truth for the whole search range [-0.05, 0.5] s) spans 10 s: a whole number of
// periods of every joint. Then an estimate a x(t - d) has its RMSE minimum exactly at tau = d
// whatever its gain a.
#include "scoring/delay_search.hpp"
#include "scoring/scores.hpp"
#include "scoring/synthetic_estimates.hpp"
#include "sensor/portable_random.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

using testing::Sine;
using testing::synthetic_estimates;

constexpr double end_s = 10.55;

struct DelayCase : ::testing::Test {
    std::vector<Sine> sines = testing::six_sines();
    KinematicSeries truth = testing::sine_truth(sines, 10000.0, end_s);
};

// Estimates that are the truth delayed by d (plus optional noise on the velocity).
KinematicSeries delayed(const std::vector<Sine>& sines, const std::vector<double>& times,
                        double delay_s, double velocity_noise = 0.0) {
    PortableRandom random(99, 0);
    std::vector<double> noise(times.size() * sines.size());
    for (double& n : noise) n = velocity_noise * random.standard_normal();
    return synthetic_estimates(
        times, sines.size(),
        [&](std::size_t j, std::size_t k, double t) {
            return sines[j].at(t - delay_s, 1) + noise[k * sines.size() + j];
        },
        [&](std::size_t j, std::size_t, double t) { return sines[j].at(t - delay_s, 2); });
}

TEST_F(DelayCase, AKnownShiftGivesThatDelayAndNoJitter) {
    for (double rate : {10000.0, 1000.0, 50.0}) {
        for (double shift : {0.0123, -0.02, 0.0, 0.31}) {
            const auto scores = score_estimates(
                truth, delayed(sines, testing::sample_times(rate, end_s), shift), {});
            for (std::size_t j = 0; j < 6; ++j) {
                EXPECT_NEAR(scores[j].vel_delay_s, shift, 1e-8) << rate << " Hz, joint " << j;
                EXPECT_NEAR(scores[j].acc_delay_s, shift, 1e-8) << rate << " Hz, joint " << j;
                // The search stops within 1e-8 s: at most 1e-8 s x 80 rad/s^2 of velocity and
                // 1e-8 s x 650 rad/s^3 of acceleration error remain.
                EXPECT_LT(scores[j].vel_jitter, 1e-6);
                EXPECT_LT(scores[j].acc_jitter, 1e-5);
            }
        }
    }
}

TEST_F(DelayCase, ShiftedEstimatesBetweenReportTimesAreScoredByInterpolation) {
    // Jittered instants: the general path, truth interpolated at every shifted time.
    std::vector<double> times;
    PortableRandom random(4, 0);
    for (int k = 1; k < 10550; ++k) times.push_back(k / 1000.0 + 4e-4 * random.uniform_symmetric());
    const auto scores = score_estimates(truth, delayed(sines, times, 0.0123), {});
    for (std::size_t j = 0; j < 6; ++j) {
        // No whole-period symmetry with random instants: the shift is still exact.
        EXPECT_NEAR(scores[j].vel_delay_s, 0.0123, 1e-8) << j;
        EXPECT_NEAR(scores[j].acc_delay_s, 0.0123, 1e-8) << j;
        EXPECT_LT(scores[j].vel_jitter, 1e-6);
    }
}

TEST_F(DelayCase, ATruthReportedAtUnevenTimesIsInterpolatedToo) {
    // Report times 1e-4 s apart +- 3e-5 s: no arithmetic location, binary search instead.
    KinematicSeries uneven;
    uneven.position_rad.joint_count = uneven.velocity_rad_s.joint_count =
        uneven.acceleration_rad_s2.joint_count = 1;
    PortableRandom random(12, 0);
    for (int i = 0; i <= 105500; ++i) {
        const double t =
            i == 0 || i == 105500 ? i / 10000.0 : i / 10000.0 + 3e-5 * random.uniform_symmetric();
        uneven.time_s.push_back(t);
        uneven.position_rad.data.push_back(sines[0].at(t, 0));
        uneven.velocity_rad_s.data.push_back(sines[0].at(t, 1));
        uneven.acceleration_rad_s2.data.push_back(sines[0].at(t, 2));
    }
    const auto scores = score_estimates(
        uneven, delayed({sines[0]}, testing::sample_times(1000.0, end_s), 0.0123), {});
    EXPECT_NEAR(scores[0].vel_delay_s, 0.0123, 1e-8);
    EXPECT_NEAR(scores[0].acc_delay_s, 0.0123, 1e-8);
    EXPECT_LT(scores[0].vel_rmse, 0.5);
}

TEST_F(DelayCase, NoiseLeavesTheDelayAndShowsAsJitter) {
    const double sigma = 0.05;
    const auto scores = score_estimates(
        truth, delayed(sines, testing::sample_times(1000.0, end_s), 0.0123, sigma), {});
    for (std::size_t j = 0; j < 6; ++j) {
        // Standard error of tau*: sigma / (RMS of the truth's acceleration * sqrt(10000)).
        const double w = 2.0 * std::numbers::pi * sines[j].frequency_hz;
        const double standard_error =
            sigma / (sines[j].amplitude_rad * w * w / std::sqrt(2.0) * 100.0);
        EXPECT_NEAR(scores[j].vel_delay_s, 0.0123, 5.0 * standard_error) << j;
        EXPECT_NEAR(scores[j].vel_jitter, sigma, 5.0 * sigma / std::sqrt(2.0 * 10000.0)) << j;
        EXPECT_LE(scores[j].vel_jitter, scores[j].vel_rmse);
    }
}

// Backward difference at rate 1/T: velocity delayed by T/2; second difference: acceleration
// delayed by T.
TEST_F(DelayCase, FiniteDifferencesDelayByHalfAStepAndAStep) {
    for (double rate : {1000.0, 100.0}) {
        const double T = 1.0 / rate;
        const std::vector<double> times = testing::sample_times(rate, end_s);
        const auto y = [&](std::size_t j, std::size_t k) {
            return sines[j].at(static_cast<double>(k) * T);
        };
        const KinematicSeries estimates = synthetic_estimates(
            times, 6,
            [&](std::size_t j, std::size_t k, double) {
                return k < 1 ? 0.0 : (y(j, k) - y(j, k - 1)) / T;
            },
            [&](std::size_t j, std::size_t k, double) {
                return k < 2 ? 0.0 : (y(j, k) - 2.0 * y(j, k - 1) + y(j, k - 2)) / (T * T);
            });
        ScoringOptions options;
        options.warmup_samples = 2;
        const auto scores = score_estimates(truth, estimates, options);
        for (std::size_t j = 0; j < 6; ++j) {
            EXPECT_NEAR(scores[j].vel_delay_s, T / 2, 1e-7) << rate << " Hz, joint " << j;
            EXPECT_NEAR(scores[j].acc_delay_s, T, 1e-7) << rate << " Hz, joint " << j;
        }
    }
}

// The least-squares slope over N samples is the velocity (N - 1) T / 2 ago.
TEST_F(DelayCase, LeastSquaresSlopeOverNSamplesDelaysByNMinusOneHalfSteps) {
    const double rate = 1000.0, T = 1.0 / rate;
    const std::vector<double> times = testing::sample_times(rate, end_s);
    for (std::size_t n : {2u, 5u, 10u, 21u}) {
        const double mean_index = (static_cast<double>(n) - 1.0) / 2.0;
        double denominator = 0.0;
        for (std::size_t i = 0; i < n; ++i) denominator += (i - mean_index) * (i - mean_index);
        const KinematicSeries estimates = synthetic_estimates(
            times, 6,
            [&](std::size_t j, std::size_t k, double) {
                if (k + 1 < n) return 0.0;
                double numerator = 0.0;  // samples k - n + 1 .. k, index i from the oldest
                for (std::size_t i = 0; i < n; ++i)
                    numerator +=
                        (i - mean_index) * sines[j].at(static_cast<double>(k + 1 + i - n) * T);
                return numerator / (denominator * T);
            },
            [&](std::size_t j, std::size_t, double t) { return sines[j].at(t, 2); });
        ScoringOptions options;
        options.warmup_samples = n - 1;
        const auto scores = score_estimates(truth, estimates, options);
        for (std::size_t j = 0; j < 6; ++j)
            EXPECT_NEAR(scores[j].vel_delay_s, (static_cast<double>(n) - 1.0) * T / 2.0, 1e-7)
                << n << " samples, joint " << j;
    }
}

TEST_F(DelayCase, AgreesWithABruteForceScanOfTheRmse) {
    // A noisy, lagged, attenuated estimate: the search must find the scan's minimum.
    const std::vector<double> times = testing::sample_times(1000.0, end_s);
    PortableRandom random(7, 0);
    std::vector<double> noise(times.size());
    for (double& n : noise) n = 0.3 * random.standard_normal();
    const KinematicSeries estimates = synthetic_estimates(
        times, 1,
        [&](std::size_t, std::size_t k, double t) {
            return 0.8 * sines[0].at(t - 0.037, 1) + noise[k];
        },
        [&](std::size_t, std::size_t, double t) { return sines[0].at(t, 2); });
    KinematicSeries one_joint = testing::sine_truth({sines[0]}, 10000.0, end_s);
    const auto scores = score_estimates(one_joint, estimates, {});

    // The delay window: estimates with t - 0.5 >= 0 and t + 0.05 <= end_s.
    std::size_t first = 0, last = times.size();
    while (times[first] < 0.5 - 1e-12) ++first;
    while (times[last - 1] > end_s - 0.05 + 1e-12) --last;
    const ScoringTruth interpolator(one_joint);
    const EstimateInstants instants{times.data() + first, last - first, 1, false};
    ShiftedSeries series{{estimates.velocity_rad_s.data.data() + first, 1}, 0, 1, 0.0};
    const auto scan = [&](double from, double to, double step) {
        double best_tau = from, best = INFINITY;
        for (double tau = from; tau <= to; tau += step) {
            series.tau_s = tau;
            const double f = shifted_error(interpolator, instants, series, false).mean_squared;
            if (f < best) best = f, best_tau = tau;
        }
        return std::make_pair(best_tau, best);
    };
    const double coarse_tau = scan(0.0, 0.1, 1e-4).first;
    const auto [best_tau, best] = scan(coarse_tau - 2e-4, coarse_tau + 2e-4, 1e-7);
    // The search stops within sqrt(2e-9 f / f'') ~ 1e-6 s; tau*'s statistical error is ~1e-4 s.
    EXPECT_NEAR(scores[0].vel_delay_s, best_tau, 2e-6);
    EXPECT_LE(scores[0].vel_jitter * scores[0].vel_jitter, best * (1.0 + 2e-9));
    EXPECT_NEAR(scores[0].vel_jitter, std::sqrt(best), 1e-9);
}

// On a signal whose energy grows over the window (a sine with a rising amplitude), a pure
// delay is found exactly by the RMSE minimum, while the peak of the plain cross-correlation
// mean(xhat(t) x(t - tau)) moves by milliseconds: its derivative at the true delay is half the
// derivative of the window's energy, not zero. (docs/metrics.md, Delay.)
TEST(DelayVersusCorrelation, RmseMinimumIsExactWhereTheCorrelationPeakIsBiased) {
    const double w = 2.0 * std::numbers::pi;
    const auto q = [&](double t, int r) {
        const double a = 1.0 + 0.1 * t, da = 0.1;  // amplitude, its rate
        if (r == 0) return a * std::sin(w * t);
        if (r == 1) return da * std::sin(w * t) + a * w * std::cos(w * t);
        return 2.0 * da * w * std::cos(w * t) - a * w * w * std::sin(w * t);
    };
    KinematicSeries truth;
    truth.position_rad.joint_count = truth.velocity_rad_s.joint_count =
        truth.acceleration_rad_s2.joint_count = 1;
    for (int i = 0; i <= 105500; ++i) {
        const double t = i / 10000.0;
        truth.time_s.push_back(t);
        truth.position_rad.data.push_back(q(t, 0));
        truth.velocity_rad_s.data.push_back(q(t, 1));
        truth.acceleration_rad_s2.data.push_back(q(t, 2));
    }
    const double delay = 0.0123;
    const std::vector<double> times = testing::sample_times(1000.0, end_s);
    const KinematicSeries estimates = synthetic_estimates(
        times, 1, [&](std::size_t, std::size_t, double t) { return q(t - delay, 1); },
        [&](std::size_t, std::size_t, double t) { return q(t - delay, 2); });
    const auto scores = score_estimates(truth, estimates, {});
    EXPECT_NEAR(scores[0].vel_delay_s, delay, 1e-8);

    // The correlation peak over the same window (estimates at 0.5 s .. end - 0.05 s).
    const TruthInterpolator interpolator(truth);
    double peak_tau = 0.0, peak = -INFINITY;
    for (double tau = 0.0; tau <= 0.03; tau += 1e-4) {
        double c = 0.0;
        for (std::size_t k = 0; k < times.size(); ++k)
            if (times[k] >= 0.5 - 1e-12 && times[k] <= end_s - 0.05 + 1e-12)
                c += estimates.velocity_rad_s.data[k] * interpolator.value(0, times[k] - tau, 1);
        if (c > peak) peak = c, peak_tau = tau;
    }
    EXPECT_GT(std::abs(peak_tau - delay), 1e-3) << "correlation peak at " << peak_tau;
}

TEST_F(DelayCase, ADelayBeyondTheRangeStopsAtItsEnd) {
    const auto scores =
        score_estimates(truth, delayed(sines, testing::sample_times(100.0, end_s), 0.6), {});
    for (std::size_t j = 0; j < 6; ++j) EXPECT_NEAR(scores[j].vel_delay_s, 0.5, 1e-9) << j;
    ScoringOptions fixed;
    fixed.delay_search_min_s = fixed.delay_search_max_s = 0.1;
    const auto at_fixed =
        score_estimates(truth, delayed(sines, testing::sample_times(100.0, end_s), 0.1), fixed);
    for (std::size_t j = 0; j < 6; ++j) {
        EXPECT_EQ(at_fixed[j].vel_delay_s, 0.1);
        EXPECT_LT(at_fixed[j].vel_jitter, 1e-9);
    }
}

TEST_F(DelayCase, ASearchRangeLongerThanTheSignalGivesNoDelay) {
    ScoringOptions options;
    options.delay_search_max_s = 11.0;
    const auto scores =
        score_estimates(truth, delayed(sines, testing::sample_times(100.0, end_s), 0.01), options);
    EXPECT_TRUE(std::isnan(scores[0].vel_delay_s));
    EXPECT_TRUE(std::isnan(scores[0].vel_jitter));
    EXPECT_GT(scores[0].vel_rmse, 0.0);  // the other metrics are still there

    options.delay_search_max_s = -1.0;  // min > max
    EXPECT_THROW(
        score_estimates(truth, delayed(sines, testing::sample_times(100.0, end_s), 0.0), options),
        ScoringError);
}

}  // namespace
}  // namespace estbench
