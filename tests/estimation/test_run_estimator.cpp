// run_estimator with real plugins: finite_difference on analytic ramps and parabolas gives
// exact answers (steps and values chosen as exact binary fractions); gaps and variances reach
// the output; a throwing update and non-finite outputs come back as data, not exceptions.
#include "estimation/run_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

const std::filesystem::path kTestPlugins = ESTBENCH_TEST_PLUGIN_DIR;
const std::filesystem::path kPlugins = ESTBENCH_PLUGIN_DIR;

std::shared_ptr<const PluginLibrary> load(const std::filesystem::path& file) {
    auto opened = PluginLibrary::open(file);
    if (auto* refused = std::get_if<RefusedPlugin>(&opened)) {
        ADD_FAILURE() << refused->reason;
        return nullptr;
    }
    return std::get<std::shared_ptr<const PluginLibrary>>(opened);
}

// q_j(t) = f_j(t) sampled at the given times.
template <class F>
PositionLog sampled(const std::vector<double>& times, std::size_t joints, F f) {
    PositionLog log;
    log.joint_names = default_joint_names(joints);
    log.time_s = times;
    log.position_rad.joint_count = joints;
    for (double t : times)
        for (std::size_t j = 0; j < joints; ++j) log.position_rad.data.push_back(f(j, t));
    log.missed_samples.assign(times.size(), 0);
    return log;
}

std::vector<double> regular_times(std::size_t n, double step) {
    std::vector<double> t(n);
    for (std::size_t k = 0; k < n; ++k) t[k] = static_cast<double>(k) * step;
    return t;
}

TEST(RunEstimator, FiniteDifferenceOnARampGivesTheExactSlope) {
    const auto library = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(library);
    // Slopes 1, -2, 0.5 rad/s at a step of 1/64 s: every difference is exact in binary.
    const double slopes[] = {1.0, -2.0, 0.5};
    const auto log = sampled(regular_times(50, 1.0 / 64), 3,
                             [&](std::size_t j, double t) { return 0.25 + slopes[j] * t; });
    EstimatorInstance instance(library, EstimatorSetup{3, 1.0 / 64, {}, {}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_TRUE(run.ok()) << run.failure->message;
    const KinematicSeries& e = run.estimates;
    ASSERT_EQ(e.sample_count(), 50u);
    EXPECT_EQ(e.time_s, log.time_s);
    EXPECT_EQ(e.joint_names, log.joint_names);
    EXPECT_FALSE(e.has_variances());
    EXPECT_TRUE(run.update_time_ns.empty());
    for (std::size_t k = 0; k < 50; ++k)
        for (std::size_t j = 0; j < 3; ++j) {
            EXPECT_EQ(e.position_rad.at(k, j), log.position_rad.at(k, j));
            EXPECT_EQ(e.velocity_rad_s.at(k, j), k >= 1 ? slopes[j] : 0.0) << k << " " << j;
            EXPECT_EQ(e.acceleration_rad_s2.at(k, j), 0.0) << k << " " << j;
        }
}

TEST(RunEstimator, FiniteDifferenceOnAParabolaWithIrregularStepsIsExact) {
    const auto library = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(library);
    // q = 3 t^2: backward velocity 3 (t_k + t_{k-1}); the three-point acceleration is 6 for any
    // steps. Steps 1/8, 1/4 and 3/8 s in turn, so the log is irregular.
    std::vector<double> times{0.0};
    for (int k = 1; k < 30; ++k) times.push_back(times.back() + 0.125 * (1 + k % 3));
    const auto log = sampled(times, 1, [](std::size_t, double t) { return 3 * t * t; });
    EstimatorInstance instance(library, EstimatorSetup{1, 0.25, {}, {}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_TRUE(run.ok());
    for (std::size_t k = 1; k < times.size(); ++k) {
        EXPECT_EQ(run.estimates.velocity_rad_s.at(k, 0), 3 * (times[k] + times[k - 1])) << k;
        if (k >= 2) {
            EXPECT_EQ(run.estimates.acceleration_rad_s2.at(k, 0), 6.0) << k;
        }
    }
}

TEST(RunEstimator, PassesGapsAndCollectsVariances) {
    const auto library = load(kTestPlugins / "setup_echo.so");
    ASSERT_TRUE(library);
    auto log = sampled(regular_times(4, 0.5), 2, [](std::size_t j, double t) { return j + t; });
    log.missed_samples = {0, 3, 0, 1};
    EstimatorInstance instance(library, EstimatorSetup{2, 0.5, {0.01, {}}, {2.0, 0.0}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_TRUE(run.ok());
    ASSERT_TRUE(run.estimates.has_variances());
    EXPECT_EQ(run.estimates.position_variance.column(1), (std::vector<double>{0, 3, 0, 1}));
    EXPECT_EQ(run.estimates.velocity_variance.column(0), (std::vector<double>(4, 0.01)));
    EXPECT_EQ(run.estimates.velocity_rad_s.column(1), (std::vector<double>{2, 3, 4, 5}));
}

TEST(RunEstimator, WithoutKeptPositionsTheOtherOutputsAreTheSame) {
    const auto library = load(kTestPlugins / "setup_echo.so");
    ASSERT_TRUE(library);
    auto log = sampled(regular_times(4, 0.5), 2, [](std::size_t j, double t) { return j + t; });
    log.missed_samples = {0, 3, 0, 1};
    const EstimatorSetup setup{2, 0.5, {0.01, {}}, {2.0, 0.0}};
    EstimatorInstance kept_instance(library, setup), skipped_instance(library, setup);
    const EstimationRun kept = run_estimator(kept_instance, log);
    RunOptions options;
    options.keep_positions = false;
    const EstimationRun skipped = run_estimator(skipped_instance, log, options);
    ASSERT_TRUE(kept.ok());
    ASSERT_TRUE(skipped.ok());
    EXPECT_FALSE(kept.estimates.position_rad.data.empty());
    EXPECT_TRUE(skipped.estimates.position_rad.data.empty());
    EXPECT_TRUE(skipped.estimates.position_variance.data.empty());
    EXPECT_EQ(skipped.estimates.joint_count(), 2u);
    EXPECT_EQ(skipped.estimates.time_s, kept.estimates.time_s);
    EXPECT_EQ(skipped.estimates.velocity_rad_s.data, kept.estimates.velocity_rad_s.data);
    EXPECT_EQ(skipped.estimates.acceleration_rad_s2.data, kept.estimates.acceleration_rad_s2.data);
    EXPECT_EQ(skipped.estimates.velocity_variance.data, kept.estimates.velocity_variance.data);
    EXPECT_EQ(skipped.estimates.acceleration_variance.data, kept.estimates.acceleration_variance.data);
}

TEST(RunEstimator, AnUnkeptPositionIsStillChecked) {
    const auto library = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(library);
    const auto log = sampled({0.0, 1.0}, 1, [](std::size_t, double) { return 1e300; });
    EstimatorInstance instance(library, EstimatorSetup{1, 1.0, {}, {}});
    RunOptions options;
    options.keep_positions = false;
    const EstimationRun run = run_estimator(instance, log, options);
    ASSERT_FALSE(run.ok());
    EXPECT_EQ(run.failure->kind, RunFailureKind::invalid_output);
    EXPECT_EQ(run.failure->quantity, "position");
    EXPECT_EQ(run.failure->value, 1e300);
}

TEST(RunEstimator, MeasuresOneCpuTimePerUpdateWhenAsked) {
    const auto library = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(library);
    const auto log = sampled(regular_times(100, 0.01), 6, [](std::size_t, double t) { return t; });
    EstimatorInstance instance(library, EstimatorSetup{6, 0.01, {}, {}});
    const EstimationRun run = run_estimator(instance, log, RunOptions{true});
    ASSERT_TRUE(run.ok());
    ASSERT_EQ(run.update_time_ns.size(), 100u);
    for (std::int64_t ns : run.update_time_ns) EXPECT_GE(ns, 0);
}

TEST(RunEstimator, AThrowingUpdateIsAFailureThatKeepsTheEarlierEstimates) {
    const auto library = load(kTestPlugins / "update_throws.so");
    ASSERT_TRUE(library);
    const auto log = sampled(regular_times(5, 0.25), 1, [](std::size_t, double t) { return t; });
    EstimatorInstance instance(library, EstimatorSetup{1, 0.25, {}, {}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_FALSE(run.ok());
    EXPECT_EQ(run.failure->kind, RunFailureKind::plugin_error);
    EXPECT_EQ(run_failure_kind_name(run.failure->kind), "plugin_error");
    EXPECT_EQ(run.failure->sample_index, 2u);
    EXPECT_EQ(run.failure->time_s, 0.5);
    EXPECT_NE(run.failure->message.find("deliberate failure on the third sample"),
              std::string::npos)
        << run.failure->message;
    EXPECT_EQ(run.estimates.sample_count(), 2u);
    EXPECT_EQ(run.estimates.position_rad.data, (std::vector<double>{0.0, 0.25}));
}

TEST(RunEstimator, AnInfiniteVelocityIsInvalidOutputNamingSampleJointAndQuantity) {
    const auto library = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(library);
    // Positions inside their bound (1e4 rad) whose difference over a tiny step overflows:
    // (1e3 - -1e3) rad / 1e-306 s = inf.
    auto log = sampled({0.0, 1.0, 2.0}, 2, [](std::size_t, double) { return 0.0; });
    log.time_s = {0.0, 1e-306, 2e-306};
    log.position_rad.data = {0.0, -1e3, 0.0, 1e3, 0.0, 1e3};
    EstimatorInstance instance(library, EstimatorSetup{2, 1.0, {}, {}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_FALSE(run.ok());
    const RunFailure& f = *run.failure;
    EXPECT_EQ(f.kind, RunFailureKind::invalid_output);
    EXPECT_EQ(run_failure_kind_name(f.kind), "invalid_output");
    EXPECT_EQ(f.sample_index, 1u);
    EXPECT_EQ(f.time_s, 1e-306);
    EXPECT_EQ(f.joint, 1u);
    EXPECT_EQ(f.quantity, "velocity");
    EXPECT_TRUE(std::isinf(f.value));
    EXPECT_EQ(f.message.rfind("plugin 'finite_difference': invalid output at sample 1 (t = 1", 0), 0u) << f.message;
    EXPECT_NE(f.message.find(" s): velocity of joint 2 is inf, expected a finite value"), std::string::npos)
        << f.message;
    EXPECT_EQ(run.estimates.sample_count(), 1u);
}

TEST(RunEstimator, ANegativeVarianceIsInvalidOutput) {
    const auto library = load(kTestPlugins / "setup_echo.so");
    ASSERT_TRUE(library);
    const auto log = sampled({0.0, 1.0}, 1, [](std::size_t, double) { return 0.0; });
    // setup_echo's acceleration variance = quantization step (unknown: 0) + offset.
    EstimatorInstance instance(library, EstimatorSetup{1, 1.0, {}, {1.0, -0.5}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_FALSE(run.ok());
    EXPECT_EQ(run.failure->kind, RunFailureKind::invalid_output);
    EXPECT_EQ(run.failure->sample_index, 0u);
    EXPECT_EQ(run.failure->quantity, "acceleration_variance");
    EXPECT_EQ(run.failure->value, -0.5);
    EXPECT_NE(run.failure->message.find("expected a finite value >= 0"), std::string::npos);
}

TEST(RunEstimator, RefusesALogThatBreaksTheHostsPromises) {
    const auto library = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(library);
    EstimatorInstance instance(library, EstimatorSetup{2, 1.0, {}, {}});
    const auto one_joint = sampled({0.0, 1.0}, 1, [](std::size_t, double) { return 0.0; });
    EXPECT_THROW(run_estimator(instance, one_joint), std::invalid_argument);
    const auto repeated_time = sampled({0.0, 1.0, 1.0}, 2, [](std::size_t, double) { return 0.0; });
    EXPECT_THROW(run_estimator(instance, repeated_time), std::invalid_argument);
}

// ABI 1.1 log estimators: one call, timed once, checked sample by sample like update's output.

TEST(RunEstimator, ALogEstimatorRunsInOneTimedCall) {
    const auto library = load(kTestPlugins / "log_echo.so");
    ASSERT_TRUE(library);
    auto log = sampled(regular_times(40, 0.25), 2, [](std::size_t j, double t) { return j + t; });
    log.missed_samples[7] = 2;
    EstimatorInstance instance(library, EstimatorSetup{2, 0.25, {}, {-1.0, 0.0, 0.0}});
    const EstimationRun run = run_estimator(instance, log, RunOptions{true});
    ASSERT_TRUE(run.ok()) << run.failure->message;
    ASSERT_TRUE(run.whole_log_time_ns.has_value());
    ASSERT_EQ(run.update_time_ns.size(), 1u);  // the call's time / 40 samples
    EXPECT_EQ(run.update_time_ns[0],
              std::llround(static_cast<double>(*run.whole_log_time_ns) / 40.0));
    const KinematicSeries& e = run.estimates;
    EXPECT_EQ(e.time_s, log.time_s);
    EXPECT_EQ(e.position_rad.data, log.position_rad.data);
    EXPECT_EQ(e.velocity_rad_s.at(39, 1), 1039.0);
    EXPECT_EQ(e.acceleration_rad_s2.at(7, 0), 2.0);
    EXPECT_EQ(e.acceleration_rad_s2.at(8, 0), 0.0);
    EXPECT_EQ(e.position_variance.at(3, 0), 0.75);
}

TEST(RunEstimator, ALogWithoutGapCountsGivesALogEstimatorZeros) {
    const auto library = load(kTestPlugins / "log_echo.so");
    ASSERT_TRUE(library);
    auto log = sampled(regular_times(5, 0.25), 1, [](std::size_t, double t) { return t; });
    log.missed_samples.clear();  // unknown: the host passes zeros
    EstimatorInstance instance(library, EstimatorSetup{1, 0.25, {}, {-1.0, 0.0, 0.0}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_TRUE(run.ok());
    EXPECT_EQ(run.estimates.acceleration_rad_s2.data, std::vector<double>(5, 0.0));
    EXPECT_TRUE(run.update_time_ns.empty());
}

TEST(RunEstimator, ALogEstimatorsNaNIsInvalidOutputKeepingTheSamplesBeforeIt) {
    const auto library = load(kTestPlugins / "log_echo.so");
    ASSERT_TRUE(library);
    const auto log = sampled(regular_times(10, 0.25), 1, [](std::size_t, double t) { return t; });
    EstimatorInstance instance(library, EstimatorSetup{1, 0.25, {}, {6.0, 0.0, 0.0}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_FALSE(run.ok());
    EXPECT_EQ(run.failure->kind, RunFailureKind::invalid_output);
    EXPECT_EQ(run.failure->sample_index, 6u);
    EXPECT_EQ(run.failure->quantity, "velocity");
    EXPECT_EQ(run.estimates.sample_count(), 6u);
}

TEST(RunEstimator, ASampleALogEstimatorLeavesUnwrittenIsInvalidOutput) {
    const auto library = load(kTestPlugins / "log_echo.so");
    ASSERT_TRUE(library);
    const auto log = sampled(regular_times(4, 0.25), 1, [](std::size_t, double t) { return t; });
    EstimatorInstance instance(library, EstimatorSetup{1, 0.25, {}, {-1.0, 0.0, 1.0}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_FALSE(run.ok());
    EXPECT_EQ(run.failure->kind, RunFailureKind::invalid_output);
    EXPECT_EQ(run.failure->sample_index, 3u);
    EXPECT_NE(run.failure->message.find("position of joint 1 is nan"), std::string::npos)
        << run.failure->message;
    EXPECT_EQ(run.estimates.sample_count(), 3u);
}

TEST(RunEstimator, AThrowingLogEstimatorIsAPluginErrorWithNoEstimates) {
    const auto library = load(kTestPlugins / "log_echo.so");
    ASSERT_TRUE(library);
    const auto log = sampled(regular_times(4, 0.25), 1, [](std::size_t, double t) { return t; });
    EstimatorInstance instance(library, EstimatorSetup{1, 0.25, {}, {-1.0, 1.0, 0.0}});
    const EstimationRun run = run_estimator(instance, log);
    ASSERT_FALSE(run.ok());
    EXPECT_EQ(run.failure->kind, RunFailureKind::plugin_error);
    EXPECT_NE(run.failure->message.find("log_echo was asked to throw"), std::string::npos);
    EXPECT_EQ(run.estimates.sample_count(), 0u);
}

}  // namespace
}  // namespace estbench
