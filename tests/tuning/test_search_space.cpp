// Search spaces: the unit cube mapped onto linear, log and integer ranges; the matrix's
// overrides checked against the plugin's declared parameter ranges.
#include "matrix/yaml_fields.hpp"
#include "tuning/search_space.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

PluginInfo two_parameter_plugin() {
    PluginInfo info;
    info.id = "toy";
    info.parameters = {{"q", "", 0.01, 0.0, 1e12, ""}, {"window", "samples", 16, 1, 64, ""}};
    return info;
}

TEST(SearchSpace, MapsTheUnitIntervalOntoEachScale) {
    SearchSpace space;
    space.base_values = {5.0, 5.0, 5.0, 7.0};
    space.dimensions = {{"a", 0, {SearchScale::linear, -1.0, 3.0}, true},
                        {"b", 1, {SearchScale::log, 1e-4, 1e2}, true},
                        {"c", 2, {SearchScale::integer, 2, 32}, true}};
    EXPECT_EQ(space.values_at({0.0, 0.0, 0.0}), (std::vector<double>{-1.0, 1e-4, 2.0, 7.0}));
    const auto mid = space.values_at({0.5, 0.5, 0.5});
    EXPECT_DOUBLE_EQ(mid[0], 1.0);
    EXPECT_NEAR(mid[1], 0.1, 1e-15);  // 10^(-4 + 0.5 * 6) = 0.1
    EXPECT_EQ(mid[2], 17.0);          // 2 + 15 = 17
    EXPECT_EQ(mid[3], 7.0);           // not searched: its base value
    const auto top = space.values_at({1.0, 1.0, 1.0});
    EXPECT_DOUBLE_EQ(top[0], 3.0);
    EXPECT_NEAR(top[1], 1e2, 1e-12);
    EXPECT_EQ(top[2], 32.0);
}

TEST(SearchSpace, OverridesAddRangesAndFixValues) {
    TuningOverride o;
    o.plugin_id = "toy";
    o.search.push_back({"q", {SearchScale::log, 1e-6, 1e3}, "m.yaml:3: q"});
    o.fixed.push_back({"window", 8.0, "m.yaml:4: window"});
    const SearchSpace space = make_search_space(two_parameter_plugin(), {}, &o);
    ASSERT_EQ(space.size(), 1u);
    EXPECT_EQ(space.dimensions[0].name, "q");
    EXPECT_TRUE(space.dimensions[0].from_matrix);
    EXPECT_EQ(space.base_values, (std::vector<double>{0.01, 8.0}));
    EXPECT_EQ(space.description(), "q=log[1e-06,1000]");
}

TEST(SearchSpace, NoDeclarationAndNoOverrideMeansNothingSearched) {
    const SearchSpace space = make_search_space(two_parameter_plugin(), {}, nullptr);
    EXPECT_EQ(space.size(), 0u);
    EXPECT_EQ(space.description(), "none");
    EXPECT_EQ(space.base_values, (std::vector<double>{0.01, 16}));
}

TEST(SearchSpace, RejectsUnknownParametersAndRangesOutsideTheDeclaredOnes) {
    TuningOverride unknown;
    unknown.search.push_back({"nope", {SearchScale::linear, 0, 1}, "m.yaml:7: tuning.estimators.toy.search.nope"});
    try {
        make_search_space(two_parameter_plugin(), {}, &unknown);
        FAIL() << "expected MatrixError";
    } catch (const MatrixError& e) {
        EXPECT_NE(std::string(e.what()).find("m.yaml:7"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("no parameter 'nope'"), std::string::npos);
    }
    TuningOverride wide;
    wide.search.push_back({"window", {SearchScale::integer, 0, 128}, "m.yaml:9: window"});
    EXPECT_THROW(make_search_space(two_parameter_plugin(), {}, &wide), MatrixError);
    TuningOverride bad_fixed;
    bad_fixed.fixed.push_back({"window", 1000, "m.yaml:9: window"});
    EXPECT_THROW(make_search_space(two_parameter_plugin(), {}, &bad_fixed), MatrixError);
}

}  // namespace
}  // namespace estbench
