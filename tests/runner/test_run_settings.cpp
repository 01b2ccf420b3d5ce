// settings.txt: every setting that decides results is listed, and a change is named with its
// old and new value.
#include "runner/run_settings.hpp"

#include "runner/truth_cache.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

MatrixPlan plan() {
    MatrixPlan p;
    p.matrix.timeout_s = 30;
    p.matrix.memory_limit_mib = 8192;
    p.matrix.keep.window_begin_s = 0;
    p.matrix.keep.window_end_s = 0.6;
    p.matrix.scoring.warmup_s = 0.1;
    p.matrix.truth_rate_hz = 1000;
    ResolvedConfiguration c;
    c.plugin_id = "kalman";
    c.plugin_version = "1.0.0";
    c.plugin_sha256 = std::string(64, 'a');
    p.configurations = {c, c};
    return p;
}

TEST(RunSettings, ListEverySettingThatDecidesResults) {
    const std::string text = run_settings_text(plan());
    for (const std::string line :
         {"limits.timeout_s=30\n", "limits.memory_mib=8192\n", "limits.cpu_time_s=none\n",
          "keep.window_s=0,0.6\n", "scoring.warmup_s=0.1\n", "truth_rate_hz=1000\n",
          "plugin kalman version=1.0.0\n"})
        EXPECT_NE(text.find(line), std::string::npos) << line << " in\n" << text;
    EXPECT_NE(text.find("truth_code_sha256=" + truth_code_version() + "\n"), std::string::npos);
    EXPECT_EQ(truth_code_version().size(), 64u);
    EXPECT_NE(text.find("plugin kalman sha256=" + std::string(64, 'a')), std::string::npos);
    EXPECT_EQ(text.find("plugin kalman version"), text.rfind("plugin kalman version"));  // once
}

TEST(RunSettings, ChangesAreNamedWithOldAndNewValues) {
    const MatrixPlan before = plan();
    MatrixPlan after = plan();
    after.matrix.timeout_s = 10;
    after.matrix.keep.window_end_s = 1;
    const auto changes = run_settings_changes(run_settings_text(before), run_settings_text(after));
    ASSERT_EQ(changes.size(), 2u);
    EXPECT_EQ(changes[0], "limits.timeout_s: 30 -> 10");
    EXPECT_EQ(changes[1], "keep.window_s: 0,0.6 -> 0,1");
    EXPECT_TRUE(run_settings_changes(run_settings_text(before), run_settings_text(before)).empty());
    EXPECT_EQ(run_settings_changes("a=1\n", "a=1\nb=2\n"), std::vector<std::string>{"b: (none) -> 2"});
}

}  // namespace
}  // namespace estbench
