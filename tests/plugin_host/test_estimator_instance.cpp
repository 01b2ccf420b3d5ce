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

}  // namespace
}  // namespace estbench
