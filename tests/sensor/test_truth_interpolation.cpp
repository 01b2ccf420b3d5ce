// Quintic Hermite truth interpolation: exact at report times, exact for quintics, and far below
// any sensor noise between the reports of a 10 kHz truth.
#include "sensor/sine_truth.hpp"
#include "series/truth_interpolation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace estbench {
namespace {

using testing::Sine;

TEST(TruthInterpolation, OneHertzSineAtTenKilohertzIsFarBelowSensorNoise) {
    const Sine sine{1.0, 1.0, 0.3, 0.0};
    const KinematicSeries truth = testing::sine_truth({sine}, 10000.0, 15.0);
    const TruthInterpolator interpolator(truth);
    EXPECT_TRUE(interpolator.uniform());
    std::mt19937_64 engine(1);
    double max_q = 0, max_qd = 0, max_qdd = 0;
    for (int i = 0; i < 20000; ++i) {
        const double t = 15.0 * static_cast<double>(engine() >> 11) * 0x1.0p-53;
        max_q = std::max(max_q, std::abs(interpolator.value(0, t, 0) - sine.at(t, 0)));
        max_qd = std::max(max_qd, std::abs(interpolator.value(0, t, 1) - sine.at(t, 1)));
        max_qdd = std::max(max_qdd, std::abs(interpolator.value(0, t, 2) - sine.at(t, 2)));
    }
    // The smallest sensor effect in the matrix, the Jaco2's encoder step, is 1.7e-6 rad.
    EXPECT_LT(max_q, 1e-12);
    // Velocity (up to 6.3 rad/s) and acceleration (up to 39 rad/s^2) carry the reported q's
    // rounding (~5e-16 rad) amplified by ~3/h and ~6/h^2.
    EXPECT_LT(max_qd, 1e-10);
    EXPECT_LT(max_qdd, 1e-5);
}

TEST(TruthInterpolation, HigherDerivativesFollowTheSignal) {
    const Sine sine{0.7, 2.0, 0.1, 0.0};
    // At 1 kHz: the truncation error still small, the rounding amplification (~60/h^3 and
    // ~720/h^4) not yet dominant. Jerk feeds only the delay search's Newton steps.
    const KinematicSeries truth = testing::sine_truth({sine}, 1000.0, 2.0);
    const TruthInterpolator interpolator(truth);
    const double w = 2.0 * std::numbers::pi * sine.frequency_hz;
    const double jerk_amplitude = sine.amplitude_rad * w * w * w;
    const double snap_amplitude = jerk_amplitude * w;
    for (double t = 0.01234; t < 2.0; t += 0.0777) {
        EXPECT_NEAR(interpolator.value(0, t, 3), sine.at(t, 3), 1e-6 * jerk_amplitude);
        EXPECT_NEAR(interpolator.value(0, t, 4), sine.at(t, 4), 1e-3 * snap_amplitude);
    }
}

TEST(TruthInterpolation, ReportTimesGiveTheReportedValues) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 1000.0, 3.0);
    const TruthInterpolator interpolator(truth);
    for (std::size_t i = 0; i < truth.sample_count(); i += 7) {
        for (std::size_t j = 0; j < truth.joint_count(); ++j) {
            EXPECT_EQ(interpolator.value(j, truth.time_s[i], 0), truth.position_rad.at(i, j));
            EXPECT_EQ(interpolator.value(j, truth.time_s[i], 1), truth.velocity_rad_s.at(i, j));
            EXPECT_EQ(interpolator.value(j, truth.time_s[i], 2),
                      truth.acceleration_rad_s2.at(i, j));
        }
    }
    const std::size_t last = truth.sample_count() - 1;
    std::vector<double> q(6), qd(6), qdd(6);
    interpolator.sample(truth.time_s[last], q.data(), qd.data(), qdd.data());
    for (std::size_t j = 0; j < 6; ++j) {
        EXPECT_EQ(q[j], truth.position_rad.at(last, j));
        EXPECT_EQ(qd[j], truth.velocity_rad_s.at(last, j));
        EXPECT_EQ(qdd[j], truth.acceleration_rad_s2.at(last, j));
    }
}

// On the report grid, grid_report() is llround's report index: at every report time, and within
// the grid's 1e-6-step tolerance either side of it (the first report included).
TEST(TruthInterpolation, GridReportIsTheNearestReportOnTheGrid) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 10000.0, 15.0);
    const TruthInterpolator interpolator(truth);
    ASSERT_TRUE(interpolator.uniform());
    const double h = interpolator.report_step_s();
    for (std::size_t i = 0; i < truth.sample_count(); i += 997) {
        const double t = truth.time_s[i];
        for (double offset : {0.0, 1e-6 * h, -1e-6 * h}) {
            if (i == 0 && offset < 0.0) continue;
            EXPECT_EQ(interpolator.grid_report(t + offset), i) << "report " << i << ", offset " << offset;
            EXPECT_EQ(interpolator.grid_report(t + offset),
                      static_cast<std::size_t>(std::llround((t + offset - interpolator.start_s()) / h)));
        }
    }
    EXPECT_EQ(interpolator.grid_report(truth.time_s.back()), truth.sample_count() - 1);
}

// A quintic polynomial is reproduced (up to rounding) whatever the report times: here uneven.
TEST(TruthInterpolation, ReproducesAQuinticOnUnevenReports) {
    const auto p = [](double t, int r) {
        const double c[6] = {0.3, -1.0, 0.5, 2.0, -0.7, 0.25};
        double value = 0.0;
        for (int n = r; n < 6; ++n) {
            double factor = 1.0;
            for (int m = 0; m < r; ++m) factor *= n - m;
            value += c[n] * factor * std::pow(t, n - r);
        }
        return value;
    };
    KinematicSeries truth;
    truth.position_rad.joint_count = truth.velocity_rad_s.joint_count =
        truth.acceleration_rad_s2.joint_count = 1;
    for (double t : {0.0, 0.1, 0.13, 0.4, 0.41, 0.9, 1.0, 1.5}) {
        truth.time_s.push_back(t);
        truth.position_rad.data.push_back(p(t, 0));
        truth.velocity_rad_s.data.push_back(p(t, 1));
        truth.acceleration_rad_s2.data.push_back(p(t, 2));
    }
    const TruthInterpolator interpolator(truth);
    EXPECT_FALSE(interpolator.uniform());
    for (double t = 0.0; t <= 1.5; t += 0.0123) {
        // Jerk and snap over the 0.01 s interval amplify rounding by ~60/h^3 and ~720/h^4.
        for (int r = 0; r <= 4; ++r)
            EXPECT_NEAR(interpolator.value(0, t, r), p(t, r), r <= 2 ? 1e-9 : 1e-6) << r;
    }
}

TEST(TruthInterpolation, RejectsWhatItCannotInterpolate) {
    KinematicSeries one = testing::sine_truth({Sine{}}, 100.0, 0.0);
    EXPECT_THROW(TruthInterpolator{one}, TruthInterpolationError);

    KinematicSeries backwards = testing::sine_truth({Sine{}}, 100.0, 1.0);
    backwards.time_s[5] = backwards.time_s[4];
    try {
        TruthInterpolator interpolator(backwards);
        FAIL() << "expected an error";
    } catch (const TruthInterpolationError& e) {
        EXPECT_NE(std::string(e.what()).find("report 5"), std::string::npos) << e.what();
    }

    KinematicSeries short_velocity = testing::sine_truth({Sine{}}, 100.0, 1.0);
    short_velocity.velocity_rad_s.data.pop_back();
    EXPECT_THROW(TruthInterpolator{short_velocity}, TruthInterpolationError);

    const KinematicSeries truth = testing::sine_truth({Sine{}}, 100.0, 1.0);
    const TruthInterpolator interpolator(truth);
    EXPECT_THROW(interpolator.value(0, 1.001, 0), TruthInterpolationError);
    EXPECT_THROW(interpolator.value(0, -0.001, 0), TruthInterpolationError);
    EXPECT_THROW(interpolator.value(1, 0.5, 0), TruthInterpolationError);
    EXPECT_THROW(hermite_weights(0.5, 0.01, 5), TruthInterpolationError);
}

}  // namespace
}  // namespace estbench
