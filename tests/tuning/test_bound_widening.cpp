// Search ranges that cannot pin a choice: which ends a value sits at (within 1 % of the span on
// the range's scale, or the end itself for integers), how far an end moves (its span, on its
// scale, never past the parameter's declared limit), and how the tables say it.
#include "tuning/bound_widening.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace estbench {
namespace {

// q: log [1e-4, 1e2] inside [0, 1e12]; window: integer [2, 16] inside [1, 64]; gain: linear
// [0, 1] inside [0, 1.5].
PluginInfo toy_plugin() {
    PluginInfo info;
    info.id = "toy";
    info.parameters = {{"q", "", 0.01, 0.0, 1e12, ""}, {"window", "samples", 8, 1, 64, ""},
                       {"gain", "", 0.5, 0.0, 1.5, ""}};
    return info;
}

SearchSpace toy_space() {
    SearchSpace space;
    space.plugin_id = "toy";
    space.base_values = {0.01, 8, 0.5};
    space.dimensions = {{"q", 0, {SearchScale::log, 1e-4, 1e2}, false},
                        {"window", 1, {SearchScale::integer, 2, 16}, false},
                        {"gain", 2, {SearchScale::linear, 0.0, 1.0}, false}};
    return space;
}

TEST(BoundWidening, InteriorChoicesAreNotPinned) {
    EXPECT_TRUE(pinned_bounds(toy_space(), {0.01, 8, 0.5}, toy_plugin()).empty());
    // Just outside the 1 % margin: 6 decades x 1 % = 0.06 decade above 1e-4.
    EXPECT_TRUE(pinned_bounds(toy_space(), {1e-4 * std::pow(10.0, 0.061), 3, 0.011}, toy_plugin()).empty());
    EXPECT_EQ(at_bound_text(toy_space(), {}, 0), "");
}

TEST(BoundWidening, FindsEachPinnedEndAndWhetherItIsTheDeclaredLimit) {
    // q within 0.06 decade of 1e2, window at its low end, gain at 0, which is gain's declared min.
    const auto pinned = pinned_bounds(toy_space(), {1e2 * std::pow(10.0, -0.05), 2, 0.0}, toy_plugin());
    ASSERT_EQ(pinned.size(), 3u);
    EXPECT_EQ(pinned[0].dimension, 0u);
    EXPECT_TRUE(pinned[0].high);
    EXPECT_FALSE(pinned[0].at_limit);
    EXPECT_EQ(pinned[1].dimension, 1u);
    EXPECT_FALSE(pinned[1].high);
    EXPECT_FALSE(pinned[1].at_limit);  // 2 > the declared 1
    EXPECT_EQ(pinned[2].dimension, 2u);
    EXPECT_FALSE(pinned[2].high);
    EXPECT_TRUE(pinned[2].at_limit);
    EXPECT_EQ(at_bound_text(toy_space(), pinned, 2),
              "q=high (still, after 2 widenings);window=low (still, after 2 widenings);gain=low (the declared limit)");
}

TEST(BoundWidening, MovesEachPinnedEndByItsSpanOnItsScaleUpToTheLimit) {
    const SearchSpace space = toy_space();
    const PluginInfo plugin = toy_plugin();
    const auto wider = widened_space(space, pinned_bounds(space, {1e2, 16, 1.0}, plugin), plugin);
    ASSERT_TRUE(wider);
    EXPECT_EQ(wider->dimensions[0].range.low, 1e-4);  // the other end stays
    EXPECT_NEAR(std::log10(wider->dimensions[0].range.high), 8.0, 1e-12);  // 2 + 6 decades
    EXPECT_EQ(wider->dimensions[1].range.high, 30.0);  // 16 + 14
    EXPECT_EQ(wider->dimensions[2].range.high, 1.5);   // 1 + 1, clamped to the declared 1.5
    // From there q's next widening stops at the declared 1e12, gain cannot move at all.
    const auto again = widened_space(*wider, pinned_bounds(*wider, {1e8, 30, 1.5}, plugin), plugin);
    ASSERT_TRUE(again);
    EXPECT_EQ(again->dimensions[0].range.high, 1e12);
    EXPECT_EQ(again->dimensions[1].range.high, 58.0);
    EXPECT_EQ(again->dimensions[2].range.high, 1.5);
}

TEST(BoundWidening, ALogLowEndWithADeclaredMinimumOfZeroMovesByDecades) {
    const SearchSpace space = toy_space();
    const PluginInfo plugin = toy_plugin();
    const auto wider = widened_space(space, pinned_bounds(space, {1e-4, 8, 0.5}, plugin), plugin);
    ASSERT_TRUE(wider);
    EXPECT_NEAR(std::log10(wider->dimensions[0].range.low), -10.0, 1e-12);
    EXPECT_GT(wider->dimensions[0].range.low, 0.0);
}

TEST(BoundWidening, NothingMovesWhenEveryPinnedEndIsALimit) {
    const SearchSpace space = toy_space();
    const PluginInfo plugin = toy_plugin();
    EXPECT_FALSE(widened_space(space, pinned_bounds(space, {0.01, 8, 0.0}, plugin), plugin));
    EXPECT_FALSE(widened_space(space, {}, plugin));
}

}  // namespace
}  // namespace estbench
