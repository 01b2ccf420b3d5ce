// EstimatorInstance against real plugins: creation and update errors become PluginError with
// the plugin's own message; setup values reach the plugin; spans have the documented shape.
#include "plugin_host/estimator_instance.hpp"
#include "plugin_host/plugin_library.hpp"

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

std::string message_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const PluginError& e) {
        return e.what();
    }
    return "(no PluginError)";
}

TEST(EstimatorInstance, AThrowingConstructorBecomesAPluginErrorWithItsMessage) {
    const auto library = load(kTestPlugins / "constructor_throws.so");
    ASSERT_TRUE(library);
    const std::string message =
        message_of([&] { EstimatorInstance instance(library, EstimatorSetup{2, 0.01, {}, {}}); });
    EXPECT_NE(message.find("plugin 'constructor_throws' failed to create an estimator"),
              std::string::npos)
        << message;
    EXPECT_NE(message.find("deliberate failure in the constructor"), std::string::npos) << message;
}

TEST(EstimatorInstance, AThrowingUpdateBecomesAPluginErrorWithItsMessageAndTime) {
    const auto library = load(kTestPlugins / "update_throws.so");
    ASSERT_TRUE(library);
    EstimatorInstance instance(library, EstimatorSetup{1, 0.25, {}, {}});
    const double q[] = {0.5};
    EXPECT_EQ(instance.update(0.0, q).position_rad[0], 0.5);
    EXPECT_EQ(instance.update(0.25, q).position_rad[0], 0.5);
    const std::string message = message_of([&] { instance.update(0.5, q); });
    EXPECT_NE(message.find("plugin 'update_throws' failed at t = 0.5"), std::string::npos)
        << message;
    EXPECT_NE(message.find("deliberate failure on the third sample"), std::string::npos)
        << message;
}

TEST(EstimatorInstance, RejectsNoJointsAndABadPeriodBeforeCallingThePlugin) {
    const auto library = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(library);
    EXPECT_NE(message_of([&] { EstimatorInstance(library, EstimatorSetup{0, 0.01, {}, {}}); })
                  .find("at least one joint"),
              std::string::npos);
    for (double period : {0.0, -1.0, std::nan(""), HUGE_VAL})
        EXPECT_NE(message_of([&] { EstimatorInstance(library, EstimatorSetup{1, period, {}, {}}); })
                      .find("period"),
                  std::string::npos)
            << period;
}

TEST(EstimatorInstance, PassesParametersSensorPeriodAndGapsToThePlugin) {
    const auto library = load(kTestPlugins / "setup_echo.so");
    ASSERT_TRUE(library);
    SensorDescription sensor{0.002, 0.0005};
    EstimatorInstance instance(library, EstimatorSetup{2, 0.125, sensor, {4.0, 0.25}});
    const double q[] = {1.5, -2.0};
    const EstimateView view = instance.update(3.0, q, 7);
    ASSERT_EQ(view.position_rad.size(), 2u);
    ASSERT_EQ(view.acceleration_variance.size(), 2u);
    EXPECT_EQ(view.position_rad[1], -2.0);
    EXPECT_EQ(view.velocity_rad_s[0], 6.0);  // gain 4 * 1.5
    EXPECT_EQ(view.velocity_rad_s[1], -8.0);
    EXPECT_EQ(view.acceleration_rad_s2[0], 0.125);
    EXPECT_EQ(view.position_variance[0], 7.0);
    EXPECT_EQ(view.velocity_variance[0], 0.002);
    EXPECT_EQ(view.acceleration_variance[0], 0.0005 + 0.25);
}

TEST(EstimatorInstance, UnknownSensorFieldsArriveAsUnknown) {
    const auto library = load(kTestPlugins / "setup_echo.so");
    ASSERT_TRUE(library);
    EstimatorInstance instance(library, EstimatorSetup{1, 0.01, {}, {1.0, 0.0}});
    const double q[] = {1.0};
    const EstimateView view = instance.update(0.0, q);
    EXPECT_EQ(view.velocity_variance[0], 0.0);      // noise bound unknown -> 0 in setup_echo
    EXPECT_EQ(view.acceleration_variance[0], 0.0);  // quantization step unknown -> 0
}

TEST(EstimatorInstance, VarianceSpansAreEmptyUnlessThePluginReportsThem) {
    const auto library = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(library);
    EstimatorInstance instance(library, EstimatorSetup{3, 0.01, {}, {}});
    const double q[] = {1.0, 2.0, 3.0};
    const EstimateView view = instance.update(0.0, q);
    EXPECT_EQ(view.velocity_rad_s.size(), 3u);
    EXPECT_TRUE(view.position_variance.empty());
    EXPECT_TRUE(view.velocity_variance.empty());
    EXPECT_TRUE(view.acceleration_variance.empty());
}

TEST(EstimatorInstance, AWrongParameterCountIsReportedByThePlugin) {
    const auto library = load(kTestPlugins / "setup_echo.so");
    ASSERT_TRUE(library);
    const std::string message =
        message_of([&] { EstimatorInstance(library, EstimatorSetup{1, 0.01, {}, {1.0}}); });
    EXPECT_NE(message.find("expected 2 parameter values, got 1"), std::string::npos) << message;
}

// ABI 1.1: the noise's kind and standard deviation, and whole-log estimators.

TEST(EstimatorInstance, NoiseKindAndStandardDeviationReachThePlugin) {
    const auto library = load(kTestPlugins / "noise_echo.so");
    ASSERT_TRUE(library);
    SensorDescription sensor;
    sensor.noise_bound_rad = 0.03;
    sensor.noise_kind = ESTBENCH_NOISE_GAUSSIAN;
    sensor.noise_std_rad = 0.01;
    EstimatorInstance instance(library, EstimatorSetup{2, 0.01, sensor, {1.0, 4.0, 0.5, 0.0}});
    const double q[] = {1.0, 2.0};
    const EstimateView view = instance.update(0.0, q);
    EXPECT_EQ(view.velocity_rad_s[1], 3.0);  // ESTBENCH_NOISE_GAUSSIAN
    EXPECT_EQ(view.acceleration_rad_s2[1], 0.01);
}

TEST(EstimatorInstance, AnUnknownNoiseArrivesAsUnknownWithNoStandardDeviation) {
    const auto library = load(kTestPlugins / "noise_echo.so");
    ASSERT_TRUE(library);
    EstimatorInstance instance(library, EstimatorSetup{1, 0.01, {}, {1.0, 4.0, 0.5, 0.0}});
    const double q[] = {1.0};
    const EstimateView view = instance.update(0.0, q);
    EXPECT_EQ(view.velocity_rad_s[0], 0.0);         // ESTBENCH_NOISE_UNKNOWN
    EXPECT_EQ(view.acceleration_rad_s2[0], -1.0);   // noise_echo's "unknown"
}

TEST(EstimatorInstance, ALogEstimatorGetsTheWholeLogSampleMajorInOneCall) {
    const auto library = load(kTestPlugins / "log_echo.so");
    ASSERT_TRUE(library);
    EstimatorInstance instance(library, EstimatorSetup{2, 0.5, {}, {-1.0, 0.0, 0.0}});
    const std::vector<double> t = {0.0, 0.5, 1.5};
    const std::vector<double> q = {1.0, -1.0, 2.0, -2.0, 3.0, -3.0};
    const std::vector<std::uint32_t> missed = {0, 0, 1};
    LogEstimates out = LogEstimates::unwritten(3, 2, true);
    instance.estimate_log(t, q, missed, out);
    EXPECT_EQ(out.position_rad, q);
    EXPECT_EQ(out.velocity_rad_s, (std::vector<double>{0, 1000, 1, 1001, 2, 1002}));
    EXPECT_EQ(out.acceleration_rad_s2, (std::vector<double>{0, 0, 0, 0, 1, 1}));
    EXPECT_EQ(out.position_variance, (std::vector<double>{0, 0, 0.5, 0.5, 1.5, 1.5}));
    EXPECT_EQ(out.velocity_variance, std::vector<double>(6, 2.0));
    EXPECT_EQ(out.acceleration_variance, std::vector<double>(6, 3.0));
}

TEST(EstimatorInstance, UnwrittenLogEstimatesAreNaNAndVariancesOnlyWhenAsked) {
    const LogEstimates with = LogEstimates::unwritten(4, 3, true);
    ASSERT_EQ(with.velocity_rad_s.size(), 12u);
    ASSERT_EQ(with.acceleration_variance.size(), 12u);
    for (double v : with.position_rad) EXPECT_TRUE(std::isnan(v));
    const LogEstimates without = LogEstimates::unwritten(4, 3, false);
    EXPECT_EQ(without.acceleration_rad_s2.size(), 12u);
    EXPECT_TRUE(without.position_variance.empty());
}

TEST(EstimatorInstance, AThrowingEstimateLogBecomesAPluginErrorWithItsMessage) {
    const auto library = load(kTestPlugins / "log_echo.so");
    ASSERT_TRUE(library);
    EstimatorInstance instance(library, EstimatorSetup{1, 0.5, {}, {-1.0, 1.0, 0.0}});
    const std::vector<double> t = {0.0, 0.5}, q = {1.0, 2.0};
    const std::vector<std::uint32_t> missed = {0, 0};
    LogEstimates out = LogEstimates::unwritten(2, 1, true);
    const std::string message = message_of([&] { instance.estimate_log(t, q, missed, out); });
    EXPECT_NE(message.find("plugin 'log_echo' failed on the whole log (2 samples): log_echo was "
                           "asked to throw"),
              std::string::npos)
        << message;
}

TEST(EstimatorInstance, EachKindOfEstimatorRefusesTheOtherKindsCall) {
    const auto log_library = load(kTestPlugins / "log_echo.so");
    const auto sample_library = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(log_library && sample_library);
    EstimatorInstance whole(log_library, EstimatorSetup{1, 0.5, {}, {-1.0, 0.0, 0.0}});
    const double q[] = {1.0};
    EXPECT_NE(message_of([&] { whole.update(0.0, q); }).find("is a whole-log estimator"),
              std::string::npos);
    EstimatorInstance sample(sample_library, EstimatorSetup{1, 0.5, {}, {}});
    const std::vector<double> t = {0.0}, p = {1.0};
    const std::vector<std::uint32_t> missed = {0};
    LogEstimates out = LogEstimates::unwritten(1, 1, false);
    EXPECT_NE(message_of([&] { sample.estimate_log(t, p, missed, out); }).find("has no estimate_log"),
              std::string::npos);
}

}  // namespace
}  // namespace estbench
