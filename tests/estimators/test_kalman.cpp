// kalman plugin (the family's 3-state member), loaded through the host: bit for bit the
// estbench 1.0 filter (a frozen copy built from its 1.0 source) with steady_state = 0 and to
// 1e-12 with the Riccati steady state, the steady state of estimators.md, exact tracking of
// parabolas (the triple integrator's model), the covariance recursion over irregular steps and
// gaps for both noise models, R and P0 from the sensor and the parameters, and bad input.
#include "estimators/causal_test_support.hpp"
#include "estimators/kalman_family_checks.hpp"
#include "estimators/plugin_runner.hpp"

#include <Eigen/Core>
#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>

namespace estbench::test {
namespace {

constexpr const char* kId = "kalman";
constexpr double kPaperBound_rad = 0.026;

RunOptions paper_sensor(std::map<std::string, double> settings = {}) {
    return with_bound(kPaperBound_rad, std::move(settings));
}

TEST(KalmanPlugin, DeclaresParametersWithUnitsDefaultsAndRanges) {
    const PluginInfo& info = built_plugin(kId)->info();
    EXPECT_TRUE(info.is_causal);
    EXPECT_TRUE(info.reports_variance);
    EXPECT_EQ(info.warmup_samples, 50u);
    expect_declared_parameters(info, {
        {"q", "(rad/s^2)^2", 0.01, 0.0, 1e12},
        {"noise_model", "", 0.0, 0.0, 1.0},
        {"q_c", "(rad/s^3)^2/Hz", 0.5, 0.0, 1e15},
        {"r", "rad^2", 0.0, 0.0, 1e6},
        {"initial_velocity_std", "rad/s", 10.0, 0.0, 1e6},
        {"initial_acceleration_std", "rad/s^2", 100.0, 0.0, 1e9},
        {"steady_state", "", 1.0, 0.0, 1.0},
    });
}

// At 50 Hz, q = 0.01, d = 0.026 (estimators.md, checked): K = [0.24215, 1.67591, 5.79933],
// posterior sigma = (0.0073869, 0.064146, 0.38012). Zero measurements keep the state at 0
// while P converges; a unit impulse then moves the state by exactly K.
TEST(KalmanPlugin, SteadyStateGainAndSigmaMatchTheReference) {
    const std::size_t n = 3001;
    Signal s = sample_signal(regular_times(n, 0.02, 0.0), [](double) { return 0.0; });
    s.position_rad[0][n - 1] = 1.0;
    const Trace out = run_plugin(kId, s, paper_sensor());
    const std::size_t before = n - 2;
    EXPECT_EQ(out.position[0][before], 0.0);
    EXPECT_NEAR(out.position[0][n - 1], 0.24215, 5e-6);
    EXPECT_NEAR(out.velocity[0][n - 1], 1.67591, 5e-6);
    EXPECT_NEAR(out.acceleration[0][n - 1], 5.79933, 5e-6);
    // 0.00738685 (to 6 significant digits) is quoted as 0.0073869 after rounding once more.
    EXPECT_NEAR(std::sqrt(out.position_variance[0][before]), 0.00738685, 5e-9);
    EXPECT_NEAR(std::sqrt(out.position_variance[0][before]), 0.0073869, 1e-7);
    EXPECT_NEAR(std::sqrt(out.velocity_variance[0][before]), 0.064146, 5e-7);
    EXPECT_NEAR(std::sqrt(out.acceleration_variance[0][before]), 0.38012, 5e-6);
    // The continuous model with q_c = q / T is the same filter to 5 digits in K at 50 Hz.
    const Trace jerk = run_plugin(kId, s, paper_sensor({{"noise_model", 1}, {"q_c", 0.5}}));
    EXPECT_NEAR(jerk.position[0][n - 1], 0.24215, 5e-6);
    EXPECT_NEAR(jerk.velocity[0][n - 1], 1.67591, 5e-6);
    EXPECT_NEAR(jerk.acceleration[0][n - 1], 5.79933, 5e-6);
}

// The declared warm-up (50 samples) covers the start-up transient of P at the paper's 50 Hz:
// every reported sigma is within 1 % of its steady value from then on. At higher rates the
// per-step filter settles over more samples; the test prints how many.
TEST(KalmanPlugin, WarmupCoversTheStartupTransientAt50Hz) {
    for (double rate_hz : {50.0, 1000.0, 10000.0}) {
        const std::size_t n = 20000;
        const Signal s =
            sample_signal(regular_times(n, 1.0 / rate_hz, 0.0), [](double) { return 0.0; });
        const Trace out = run_plugin(kId, s, paper_sensor());
        const std::vector<std::vector<double>>* variances[] = {
            &out.position_variance, &out.velocity_variance, &out.acceleration_variance};
        std::size_t settled = 0;  // first sample from which all sigmas stay within 1 %
        for (std::size_t k = 0; k < n; ++k)
            for (const auto* v : variances)
                if (std::fabs(std::sqrt((*v)[0][k] / (*v)[0][n - 1]) - 1.0) > 0.01) {
                    settled = k + 1;
                }
        std::cout << rate_hz << " Hz: sigmas within 1 % of steady state from sample " << settled
                  << "\n";
        if (rate_hz == 50.0) {
            EXPECT_LE(settled, built_plugin(kId)->info().warmup_samples);
        }
    }
}

// A parabola is a trajectory of the triple integrator with zero process noise: once the
// start-up error has decayed, the filter tracks it exactly, for both noise models.
TEST(KalmanPlugin, TracksParabolaExactlyAfterStartup) {
    const Signal s = sample_signal(regular_times(1500), parabola);
    for (double model : {0.0, 1.0}) {
        const Trace out = run_plugin(kId, s, paper_sensor({{"noise_model", model}}));
        for (std::size_t k = 1000; k < s.samples(); ++k) {
            const double t = s.time_s[k];
            EXPECT_NEAR(out.position[0][k], parabola(t), 1e-10) << "k = " << k;
            EXPECT_NEAR(out.velocity[0][k], 0.9 - 0.7 * t, 1e-9) << "k = " << k;
            EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-8) << "k = " << k;
        }
    }
}

TEST(KalmanPlugin, TracksParabolaExactlyOverIrregularStepsAndGaps) {
    const Signal full = sample_signal(jittered_times(1600, 0.4, 11), parabola);
    const Signal s = drop_samples(full, {300, 301, 302, 303, 700, 1100, 1101});
    const Trace out = run_plugin(kId, s, paper_sensor());
    for (std::size_t k = 1000; k < s.samples(); ++k) {
        const double t = s.time_s[k];
        EXPECT_NEAR(out.velocity[0][k], 0.9 - 0.7 * t, 1e-9) << "k = " << k;
        EXPECT_NEAR(out.acceleration[0][k], -0.7, 1e-8) << "k = " << k;
    }
}

// The covariance the plugin reports, against the textbook recursion written out here:
// P- = F P F' + Q(dt), K = P- H' / (H P- H' + R), P = (I - K H) P-, with
// Q(dt) = diag(0, 0, q dt/T) (per step) or the white-jerk integral (continuous).
Eigen::Matrix3d reference_q(int model, double q, double q_c, double period, double dt) {
    Eigen::Matrix3d noise = Eigen::Matrix3d::Zero();
    if (model == 0) {
        noise(2, 2) = q * dt / period;
    } else {
        noise << std::pow(dt, 5) / 20, std::pow(dt, 4) / 8, std::pow(dt, 3) / 6,
                 std::pow(dt, 4) / 8, std::pow(dt, 3) / 3, dt * dt / 2,
                 std::pow(dt, 3) / 6, dt * dt / 2, dt;
        noise *= q_c;
    }
    return noise;
}

void expect_covariance_follows_reference(int model, const Signal& s) {
    const double period = 0.02, q = 0.03, q_c = 2.0, r = 1e-4;
    RunOptions options;
    options.nominal_period_s = period;
    options.settings = {{"noise_model", model}, {"q", q}, {"q_c", q_c}, {"r", r},
                        {"initial_velocity_std", 3.0}, {"initial_acceleration_std", 20.0}};
    const Trace out = run_plugin(kId, s, options);
    Eigen::Matrix3d p = Eigen::Vector3d(r, 9.0, 400.0).asDiagonal();
    for (std::size_t k = 0; k < s.samples(); ++k) {
        if (k > 0) {
            const double dt = s.time_s[k] - s.time_s[k - 1];
            Eigen::Matrix3d f;
            f << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
            const Eigen::Matrix3d prior =
                f * p * f.transpose() + reference_q(model, q, q_c, period, dt);
            const Eigen::Vector3d gain = prior.col(0) / (prior(0, 0) + r);
            Eigen::Matrix3d kh = Eigen::Matrix3d::Zero();
            kh.col(0) = gain;
            p = (Eigen::Matrix3d::Identity() - kh) * prior;
        }
        EXPECT_NEAR(out.position_variance[0][k], p(0, 0), 1e-9 * p(0, 0)) << "k = " << k;
        EXPECT_NEAR(out.velocity_variance[0][k], p(1, 1), 1e-9 * p(1, 1)) << "k = " << k;
        EXPECT_NEAR(out.acceleration_variance[0][k], p(2, 2), 1e-9 * p(2, 2)) << "k = " << k;
    }
}

TEST(KalmanPlugin, CovarianceUsesTheActualStepForBothNoiseModels) {
    const Signal full = sample_signal(jittered_times(400, 0.5, 3, 0.02, 0.0), parabola);
    const Signal s = drop_samples(full, {50, 51, 52, 53, 54, 200});
    for (int model : {0, 1}) {
        SCOPED_TRACE(model);
        expect_covariance_follows_reference(model, s);
    }
}

TEST(KalmanPlugin, GapWidensTheReportedVariance) {
    const Signal full = sample_signal(regular_times(400, 0.02, 0.0), parabola);
    const Signal s = drop_samples(full, {300, 301, 302, 303, 304});
    const Trace out = run_plugin(kId, s, paper_sensor());
    const std::size_t after_gap = 300;  // the first sample after the gap, in the kept samples
    ASSERT_EQ(s.missed_samples[after_gap], 5u);
    EXPECT_GT(out.velocity_variance[0][after_gap], 1.3 * out.velocity_variance[0][after_gap - 1]);
    EXPECT_GT(out.acceleration_variance[0][after_gap],
              out.acceleration_variance[0][after_gap - 1]);
}

TEST(KalmanPlugin, StartsAtTheFirstMeasurementWithP0) {
    const Signal s = sample_signal(regular_times(3), parabola);
    const Trace out = run_plugin(kId, s, paper_sensor());
    EXPECT_EQ(out.position[0][0], s.position_rad[0][0]);
    EXPECT_EQ(out.velocity[0][0], 0.0);
    EXPECT_EQ(out.acceleration[0][0], 0.0);
    EXPECT_DOUBLE_EQ(out.position_variance[0][0], kPaperBound_rad * kPaperBound_rad / 3.0);
    EXPECT_DOUBLE_EQ(out.velocity_variance[0][0], 100.0);
    EXPECT_DOUBLE_EQ(out.acceleration_variance[0][0], 1e4);
}

TEST(KalmanPlugin, MeasurementVarianceFromSensorOrParameter) {
    const Signal s = sample_signal(regular_times(2), parabola);
    RunOptions quantized = paper_sensor();
    quantized.sensor.quantization_step_rad = 0.01;
    EXPECT_DOUBLE_EQ(run_plugin(kId, s, quantized).position_variance[0][0],
                     0.026 * 0.026 / 3.0 + 0.01 * 0.01 / 12.0);
    RunOptions only_steps;
    only_steps.sensor.quantization_step_rad = 0.01;
    EXPECT_DOUBLE_EQ(run_plugin(kId, s, only_steps).position_variance[0][0], 0.01 * 0.01 / 12.0);
    RunOptions set_r;
    set_r.settings = {{"r", 4e-6}};
    EXPECT_DOUBLE_EQ(run_plugin(kId, s, set_r).position_variance[0][0], 4e-6);
    EXPECT_DOUBLE_EQ(run_plugin(kId, s, paper_sensor({{"r", 4e-6}})).position_variance[0][0], 4e-6);
}

void expect_create_error(const RunOptions& options, const std::string& fragment) {
    const Signal s = sample_signal(regular_times(2), parabola);
    try {
        run_plugin(kId, s, options);
        ADD_FAILURE() << "expected an error containing '" << fragment << "'";
    } catch (const PluginError& e) {
        EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
}

TEST(KalmanPlugin, RefusesToGuessTheMeasurementVariance) {
    expect_create_error(RunOptions{}, "no measurement variance");
    RunOptions noiseless;
    noiseless.sensor.noise_bound_rad = 0.0;
    expect_create_error(noiseless, "R would be 0");
    expect_create_error(paper_sensor({{"noise_model", 0.5}}), "noise_model must be 0");
}

// The finiteness check reads exponent bits (kalman_filter.hpp): every kind of non-finite value
// in any joint, or in the timestamp, is refused; the extreme finite values are not.
TEST(KalmanPlugin, RefusesEveryNonFiniteValueAndAcceptsExtremeFiniteOnes) {
    const double inf = std::numeric_limits<double>::infinity();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto six_joints = [](Signal s) {
        s.position_rad.assign(6, s.position_rad[0]);
        return s;
    };
    for (const char* id : {"kalman", "kalman_cv", "kalman_cj"}) {
        for (const double bad : {inf, -inf, nan, -nan}) {
            Signal signal = six_joints(sample_signal({0.0, 0.02, 0.04, 0.06}, parabola));
            signal.position_rad[5][2] = bad;
            expect_plugin_error(id, signal, paper_sensor(), "joint 6 is not finite");
            Signal time = six_joints(sample_signal({0.0, 0.02, 0.04, 0.06}, parabola));
            time.time_s[2] = bad;  // not the first step: that sets the nominal period
            expect_plugin_error(id, time, paper_sensor(), "timestamp is not finite");
        }
        for (const double extreme : {std::numeric_limits<double>::max(),
                                     -std::numeric_limits<double>::max(),
                                     std::numeric_limits<double>::denorm_min(), -0.0}) {
            Signal signal = six_joints(sample_signal({0.0, 0.02, 0.04, 0.06}, parabola));
            signal.position_rad[5][2] = extreme;
            EXPECT_NO_THROW(run_plugin(id, signal, paper_sensor())) << id << " " << extreme;
        }
    }
}

TEST(KalmanPlugin, RejectsNonIncreasingTimeAndNonFinitePositions) {
    Signal back = sample_signal({0.0, 0.02, 0.02}, parabola);
    try {
        run_plugin(kId, back, paper_sensor());
        ADD_FAILURE() << "expected an error";
    } catch (const PluginError& e) {
        EXPECT_NE(std::string(e.what()).find("strictly increase"), std::string::npos) << e.what();
    }
    Signal nan = sample_signal({0.0, 0.02, 0.04}, parabola);
    nan.position_rad[0][2] = std::nan("");
    try {
        run_plugin(kId, nan, paper_sensor());
        ADD_FAILURE() << "expected an error";
    } catch (const PluginError& e) {
        EXPECT_NE(std::string(e.what()).find("joint 1 is not finite"), std::string::npos)
            << e.what();
    }
}

// All joints share one covariance; each joint's state must still be its own.
TEST(KalmanPlugin, JointsAreIndependent) {
    const std::vector<double> times = jittered_times(500, 0.3, 5);
    Signal six;
    six.time_s = times;
    for (std::size_t c = 0; c < 6; ++c) {
        UniformNoise noise(0.026, 100 + c);
        std::vector<double> y;
        const double joint = static_cast<double>(c);
        for (double t : times) y.push_back(std::sin((1.0 + joint) * t + joint) + noise());
        six.position_rad.push_back(y);
    }
    const Trace all = run_plugin(kId, six, paper_sensor());
    for (std::size_t c = 0; c < 6; ++c) {
        Signal one;
        one.time_s = times;
        one.position_rad.push_back(six.position_rad[c]);
        const Trace alone = run_plugin(kId, one, paper_sensor());
        EXPECT_EQ(alone.velocity[0], all.velocity[c]) << "joint " << c;
        EXPECT_EQ(alone.acceleration[0], all.acceleration[c]) << "joint " << c;
        EXPECT_EQ(alone.velocity_variance[0], all.velocity_variance[c]) << "joint " << c;
    }
}

// The frozen estbench 1.0 kalman (tests/estimators/kalman_1_0), built into its own folder.
std::shared_ptr<const PluginLibrary> kalman_1_0() {
    static const PluginCatalog catalog = PluginCatalog::discover({ESTBENCH_FROZEN_PLUGIN_DIR});
    auto plugin = catalog.find("kalman_1_0");
    if (!plugin) throw std::runtime_error("kalman_1_0 not found in " ESTBENCH_FROZEN_PLUGIN_DIR);
    return plugin;
}

// Six noisy joints (sines, uniform noise d or quantized to step s) at the given times.
Signal six_noisy_joints(const std::vector<double>& times, double bound_rad, double step_rad) {
    Signal s;
    s.time_s = times;
    for (std::size_t c = 0; c < 6; ++c) {
        UniformNoise noise(bound_rad, 40 + c);
        std::vector<double> y;
        const double joint = static_cast<double>(c);
        for (double t : times) {
            double value = (0.5 + 0.1 * joint) * std::sin((1.0 + 0.3 * joint) * t + joint);
            if (step_rad > 0.0) value = step_rad * std::round(value / step_rad);
            y.push_back(value + noise());
        }
        s.position_rad.push_back(y);
    }
    return s;
}

// Times as the harness makes them: k / rate.
std::vector<double> harness_times(std::size_t n, double rate_hz) {
    std::vector<double> t(n);
    for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) / rate_hz;
    return t;
}

double max_difference(const std::vector<std::vector<double>>& a,
                      const std::vector<std::vector<double>>& b) {
    double worst = 0.0;
    for (std::size_t c = 0; c < a.size(); ++c)
        for (std::size_t k = 0; k < a[c].size(); ++k)
            worst = std::max(worst, std::fabs(a[c][k] - b[c][k]));
    return worst;
}

struct SensorCase {
    const char* name;
    double bound_rad, step_rad;
};
constexpr SensorCase kSensors[] = {{"paper", 0.026, 0.0}, {"encoder", 0.0, 1.7044e-6}};

RunOptions sensor_options(const SensorCase& sensor, std::map<std::string, double> settings) {
    RunOptions options;
    if (sensor.bound_rad > 0.0) options.sensor.noise_bound_rad = sensor.bound_rad;
    if (sensor.step_rad > 0.0) options.sensor.quantization_step_rad = sensor.step_rad;
    options.settings = std::move(settings);
    return options;
}

void expect_identical(const Trace& a, const Trace& b) {
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.velocity, b.velocity);
    EXPECT_EQ(a.acceleration, b.acceleration);
    EXPECT_EQ(a.position_variance, b.position_variance);
    EXPECT_EQ(a.velocity_variance, b.velocity_variance);
    EXPECT_EQ(a.acceleration_variance, b.acceleration_variance);
}

// steady_state = 0: every output, bit for bit, over regular (harness) times, jittered times
// and gaps, both noise models, both sensors, several q.
TEST(KalmanPlugin, WithoutSteadyStateReproducesEstbench10BitForBit) {
    for (const SensorCase& sensor : kSensors) {
        for (double rate_hz : {50.0, 1000.0}) {
            const Signal regular = six_noisy_joints(harness_times(3000, rate_hz), sensor.bound_rad,
                                                    sensor.step_rad);
            const Signal gaps = drop_samples(
                six_noisy_joints(jittered_times(3000, 0.3, 7, 1.0 / rate_hz, 0.0),
                                 sensor.bound_rad, sensor.step_rad),
                {100, 101, 102, 900, 2000, 2001});
            for (const Signal* s : {&regular, &gaps})
                for (double model : {0.0, 1.0})
                    for (double q : {1e-4, 0.01, 10.0}) {
                        SCOPED_TRACE(::testing::Message() << sensor.name << " " << rate_hz
                                     << " Hz model " << model << " q " << q);
                        const std::map<std::string, double> set = {
                            {"noise_model", model}, {"q", q}, {"q_c", q * rate_hz}};
                        RunOptions options = sensor_options(sensor, set);
                        options.nominal_period_s = 1.0 / rate_hz;
                        const Trace old = run_plugin(kalman_1_0(), *s, options);
                        options.settings["steady_state"] = 0.0;
                        expect_identical(run_plugin(kId, *s, options), old);
                    }
        }
    }
}

double largest(const std::vector<std::vector<double>>& a) {
    double worst = 0.0;
    for (const auto& joint : a)
        for (double v : joint) worst = std::max(worst, std::fabs(v));
    return worst;
}

// The largest difference relative to the largest value of the 1.0 output.
double relative_difference(const std::vector<std::vector<double>>& now,
                           const std::vector<std::vector<double>>& old) {
    return max_difference(now, old) / largest(old);
}

// For variances, which start at P0 (1e4 rad^2/s^4): from sample `from` on, relative to the
// 1.0 filter's last value.
double variance_difference(const std::vector<std::vector<double>>& now,
                           const std::vector<std::vector<double>>& old, std::size_t from) {
    double worst = 0.0;
    for (std::size_t c = 0; c < old.size(); ++c)
        for (std::size_t k = from; k < old[c].size(); ++k)
            worst = std::max(worst, std::fabs(now[c][k] - old[c][k]) / old[c].back());
    return worst;
}

// steady_state = 1 (the default) against the 1.0 filter, on exactly regular steps
// (T = 2^-6 s, every time exact in binary): every output within 1e-12 of the 1.0 output's
// scale on the paper's sensor. On the encoder (R = 2.4e-13 rad^2) the 1.0 recursion itself
// cycles in its last ~1e-9 once converged (Joseph form with K0 = 1 - 1e-7), so there the
// bound is 1e-9 (and 1e-6 for the variances, relative to their own steady values). The
// variances on the paper sensor: within 2e-12 of their steady values (measured 1.03e-12: the
// 1.0 recursion still creeps after the freeze for the slowest filter, q = 1e-4). On the
// harness's k / rate times, where the 1.0 recursion follows the timestamps' last-bit
// rounding, the differences are printed and bounded at 1e-9.
TEST(KalmanPlugin, SteadyStateEqualsTheRecursionTo1e12) {
    for (const SensorCase& sensor : kSensors) {
        const double bound = sensor.bound_rad > 0.0 ? 1e-12 : 1e-9;
        const double variance_bound = sensor.bound_rad > 0.0 ? 2e-12 : 1e-6;
        for (double model : {0.0, 1.0}) {
            for (double q : {1e-4, 0.01, 10.0}) {
                SCOPED_TRACE(::testing::Message() << sensor.name << " model " << model << " q "
                                                  << q);
                const double period = 0x1p-6;
                const Signal s = six_noisy_joints(regular_times(20000, period, 0.0),
                                                  sensor.bound_rad, sensor.step_rad);
                RunOptions options =
                    sensor_options(sensor, {{"noise_model", model}, {"q", q}, {"q_c", q / period}});
                const Trace old = run_plugin(kalman_1_0(), s, options);
                const Trace now = run_plugin(kId, s, options);
                const double differences[] = {
                    relative_difference(now.position, old.position),
                    relative_difference(now.velocity, old.velocity),
                    relative_difference(now.acceleration, old.acceleration),
                    variance_difference(now.position_variance, old.position_variance, 200),
                    variance_difference(now.velocity_variance, old.velocity_variance, 200),
                    variance_difference(now.acceleration_variance, old.acceleration_variance,
                                        200)};
                std::cout << sensor.name << " model " << model << " q " << q
                          << ": relative differences (x, v, a, Px, Pv, Pa)";
                for (int i = 0; i < 6; ++i) {
                    std::cout << " " << differences[i];
                    EXPECT_LE(differences[i], i < 3 ? bound : variance_bound) << i;
                }
                std::cout << "\n";
                // Steady state took over: the reported variance is constant at the end.
                EXPECT_EQ(now.velocity_variance[0][19000], now.velocity_variance[0][19999]);
            }
        }
    }
    for (double rate_hz : {50.0, 1000.0, 10000.0}) {
        const Signal s = six_noisy_joints(harness_times(30000, rate_hz), 0.026, 0.0);
        RunOptions options = with_bound(0.026);
        options.nominal_period_s = 1.0 / rate_hz;
        const Trace old = run_plugin(kalman_1_0(), s, options);
        const Trace now = run_plugin(kId, s, options);
        std::cout << rate_hz << " Hz, k/rate times: relative differences position "
                  << relative_difference(now.position, old.position) << ", velocity "
                  << relative_difference(now.velocity, old.velocity) << ", acceleration "
                  << relative_difference(now.acceleration, old.acceleration) << "\n";
        EXPECT_LE(relative_difference(now.velocity, old.velocity), 1e-9);
        EXPECT_LE(relative_difference(now.acceleration, old.acceleration), 1e-9);
    }
}

// Data drawn from the model itself (per-step white jerk q, Gaussian R): each reported
// variance matches the actual squared error on average (NEES near 1), with and without the
// steady state.
TEST(KalmanPlugin, VariancesAreConsistentOnDataDrawnFromTheModel) {
    const double period = 0.02, q = 0.05, r = 1e-4;
    const ModelData data = draw_from_model(3, 6, 6000, period, q, r, 2024);
    for (double steady : {0.0, 1.0}) {
        RunOptions options;
        options.settings = {{"q", q}, {"r", r}, {"steady_state", steady}};
        const Trace out = run_plugin(kId, data.measured, options);
        const double p = nees(out.position, data.position, out.position_variance, 200);
        const double v = nees(out.velocity, data.velocity, out.velocity_variance, 200);
        const double a = nees(out.acceleration, data.acceleration, out.acceleration_variance, 200);
        std::cout << "NEES (steady_state " << steady << "): position " << p << ", velocity " << v
                  << ", acceleration " << a << "\n";
        for (double value : {p, v, a}) {
            EXPECT_GT(value, 0.9);
            EXPECT_LT(value, 1.1);
        }
    }
}

}  // namespace
}  // namespace estbench::test
