// resolve_parameters, parse_parameter_setting and format_parameters on a hand-made plugin
// description: defaults, overrides, unknown names, ranges, and malformed NAME=VALUE texts.
#include "plugin_host/parameter_values.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

PluginInfo two_parameter_plugin() {
    PluginInfo info;
    info.id = "probe";
    info.parameters = {{"window", "samples", 8.0, 1.0, 64.0, "window cap"},
                       {"q", "(rad/s^3)^2", 0.01, 0.0, 1e6, "process noise"}};
    return info;
}

std::string error_of(const std::function<void()>& action) {
    try {
        action();
    } catch (const ParameterError& e) {
        return e.what();
    }
    return "(no ParameterError)";
}

TEST(ResolveParameters, FillsDefaultsInDeclaredOrder) {
    EXPECT_EQ(resolve_parameters(two_parameter_plugin(), {}), (std::vector<double>{8.0, 0.01}));
}

TEST(ResolveParameters, TakesGivenValuesIncludingTheRangeEnds) {
    EXPECT_EQ(resolve_parameters(two_parameter_plugin(), {{"q", 1e6}, {"window", 1.0}}),
              (std::vector<double>{1.0, 1e6}));
}

TEST(ResolveParameters, AnUnknownNameListsTheKnownOnes) {
    const std::string message =
        error_of([] { resolve_parameters(two_parameter_plugin(), {{"windows", 3.0}}); });
    EXPECT_EQ(message, "plugin 'probe' has no parameter 'windows' (its parameters: window, q)");
}

TEST(ResolveParameters, AValueOutsideTheRangeNamesTheRangeAndUnit) {
    const std::string message =
        error_of([] { resolve_parameters(two_parameter_plugin(), {{"window", 65.0}}); });
    EXPECT_EQ(message, "plugin 'probe': parameter 'window' = 65 is outside its range [1, 64] samples");
    EXPECT_NE(error_of([] { resolve_parameters(two_parameter_plugin(), {{"q", -0.5}}); })
                  .find("'q' = -0.5 is outside its range [0, 1e+06] (rad/s^3)^2"),
              std::string::npos);
}

TEST(ResolveParameters, APluginWithoutParametersSaysNone) {
    PluginInfo none;
    none.id = "finite_difference";
    EXPECT_EQ(error_of([&] { resolve_parameters(none, {{"q", 1.0}}); }),
              "plugin 'finite_difference' has no parameter 'q' (its parameters: none)");
}

TEST(ParseParameterSetting, ReadsNameEqualsValueAndTheLastRepeatWins) {
    std::map<std::string, double> settings;
    parse_parameter_setting("q=0.25", settings);
    parse_parameter_setting("window=1e1", settings);
    parse_parameter_setting("q=-3", settings);
    EXPECT_EQ(settings, (std::map<std::string, double>{{"q", -3.0}, {"window", 10.0}}));
}

TEST(ParseParameterSetting, RejectsMalformedTextsWithTheTextInTheMessage) {
    for (const char* text : {"q", "=1", "q=", "q=abc", "q=1.5x", "q=nan", "q=inf", "q= 1"}) {
        std::map<std::string, double> settings;
        const std::string message = error_of([&] { parse_parameter_setting(text, settings); });
        EXPECT_NE(message.find(std::string("'") + text + "'"), std::string::npos)
            << text << ": " << message;
        EXPECT_TRUE(settings.empty()) << text;
    }
}

TEST(FormatParameters, WritesShortestRoundTripValuesInDeclaredOrder) {
    EXPECT_EQ(format_parameters(two_parameter_plugin(), {8.0, 0.01}), "window=8;q=0.01");
    EXPECT_EQ(format_parameters(two_parameter_plugin(), {1.0, 1.0 / 3.0}),
              "window=1;q=0.3333333333333333");
}

}  // namespace
}  // namespace estbench
