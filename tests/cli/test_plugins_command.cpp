// `estbench plugins` end to end, through the real binary: the ABI version, the kind of
// estimator (causal, non-causal whole-log), warm-up in samples and seconds, and each
// parameter's tuning range (ABI 1.1) are printed; refused files come with their reason.
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace estbench {
namespace {

using testing::read_text;
using testing::ScratchDir;

const std::string kTestPlugins = ESTBENCH_TEST_PLUGIN_DIR;

std::string plugins_output(const std::string& arguments) {
    ScratchDir dir;
    const auto output = dir / "out.txt";
    const std::string command =
        "'" ESTBENCH_CLI "' plugins " + arguments + " > '" + output.string() + "' 2>&1";
    const int status = std::system(command.c_str());
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
    return read_text(output);
}

bool contains(const std::string& text, const std::string& words) {
    return text.find(words) != std::string::npos;
}

TEST(PluginsCommand, ShowsTheKindWarmupsAndTuningRangesOfAnAbi11Plugin) {
    const std::string out = plugins_output("--plugin-dir '" + kTestPlugins + "'");
    EXPECT_TRUE(contains(out, "ABI 1.1, causal, no variances, warm-up 1 samples and 0.25 s\n"))
        << out;
    EXPECT_TRUE(contains(out, "--set q=1 [(rad/s^2)^2]  range [0, 1e+06]  tune log [0.001, 1000]"))
        << out;
    EXPECT_TRUE(contains(out, "--set window=4 [samples]  range [1, 64]  tune integer [2, 32]"))
        << out;
    EXPECT_TRUE(contains(out, "--set fixed=0  range [-1, 1]  not tuned")) << out;
    EXPECT_TRUE(contains(out, "ABI 1.1, non-causal whole-log estimator, reports variances")) << out;
    EXPECT_TRUE(contains(out, "parameter 'window_s': log tuning range [0, 0.5] needs low > 0"))
        << out;
}

TEST(PluginsCommand, ShowsTheShippedSmootherAsAWholeLogEstimator) {
    const std::string out = plugins_output("");
    const auto at = out.find("savitzky_golay_centred  1.0.0");
    ASSERT_NE(at, std::string::npos) << out;
    const std::string entry = out.substr(at, out.find("\n", out.find("--set order", at)) - at);
    EXPECT_TRUE(contains(entry, "non-causal whole-log estimator, no variances, warm-up 0 samples\n"))
        << entry;
    EXPECT_TRUE(contains(entry, "--set window_s=0.2 [s]  range [1e-06, 100]  tune log [0.02, 2]"))
        << entry;
    EXPECT_TRUE(contains(entry, "--set order=2  range [2, 3]  tune integer [2, 3]")) << entry;
    EXPECT_TRUE(contains(out, "finite_difference  1.0.0")) << out;
}

}  // namespace
}  // namespace estbench
