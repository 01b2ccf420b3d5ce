// PluginLibrary::open on real libraries: each misbehaving one is refused with a reason that
// says what is wrong; good ones are accepted with their descriptor copied faithfully.
#include "plugin_host/plugin_library.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace estbench {
namespace {

const std::filesystem::path kTestPlugins = ESTBENCH_TEST_PLUGIN_DIR;
const std::filesystem::path kPlugins = ESTBENCH_PLUGIN_DIR;

std::string refusal(const std::filesystem::path& file) {
    auto opened = PluginLibrary::open(file);
    const auto* refused = std::get_if<RefusedPlugin>(&opened);
    if (refused == nullptr) return "(accepted)";
    EXPECT_EQ(refused->file, file);
    return refused->reason;
}

std::shared_ptr<const PluginLibrary> accepted(const std::filesystem::path& file) {
    auto opened = PluginLibrary::open(file);
    if (const auto* refused = std::get_if<RefusedPlugin>(&opened)) {
        ADD_FAILURE() << file << " refused: " << refused->reason;
        return nullptr;
    }
    return std::get<std::shared_ptr<const PluginLibrary>>(opened);
}

TEST(PluginLibrary, RefusesALibraryWithoutTheEntryPoint) {
    const std::string reason = refusal(kTestPlugins / "no_entry_point.so");
    EXPECT_NE(reason.find("not an estbench plugin"), std::string::npos) << reason;
    EXPECT_NE(reason.find("estbench_plugin_descriptor"), std::string::npos) << reason;
}

TEST(PluginLibrary, RefusesAnotherAbiMajorVersionAndSaysWhichOne) {
    // wrong_abi_major aborts if any of its functions is called: refusing must not call them.
    const std::string reason = refusal(kTestPlugins / "wrong_abi_major.so");
    EXPECT_NE(reason.find("ABI 99.0"), std::string::npos) << reason;
    EXPECT_NE(reason.find("this host speaks ABI 1.1"), std::string::npos) << reason;
}

TEST(PluginLibrary, RefusesAPluginWhoseInfoThrows) {
    const std::string reason = refusal(kTestPlugins / "info_throws.so");
    EXPECT_NE(reason.find("returned no descriptor"), std::string::npos) << reason;
}

TEST(PluginLibrary, RefusesAFileThatIsNotASharedLibraryWithTheLoadersReason) {
    const std::string reason = refusal(kTestPlugins / "not_a_library.so");
    EXPECT_NE(reason.find("cannot be loaded as a shared library"), std::string::npos) << reason;
    EXPECT_NE(reason.find("invalid ELF header"), std::string::npos) << reason;
    EXPECT_EQ(reason.find("Bad file descriptor"), std::string::npos) << reason;
}

TEST(PluginLibrary, RefusesAMissingFile) {
    const std::string reason = refusal(kTestPlugins / "no_such_plugin.so");
    EXPECT_NE(reason.find("No such file"), std::string::npos) << reason;
}

TEST(PluginLibrary, AcceptsFiniteDifferenceAndCopiesItsDescriptor) {
    const auto library = accepted(kPlugins / "finite_difference.so");
    ASSERT_TRUE(library);
    const PluginInfo& info = library->info();
    EXPECT_EQ(info.id, "finite_difference");
    EXPECT_FALSE(info.version.empty());
    EXPECT_TRUE(info.is_causal);
    EXPECT_FALSE(info.reports_variance);
    EXPECT_EQ(info.warmup_samples, 2u);
    EXPECT_TRUE(info.parameters.empty());
    EXPECT_EQ(info.abi_version_major, ESTBENCH_ABI_VERSION_MAJOR);
    EXPECT_EQ(info.abi_version_minor, ESTBENCH_ABI_VERSION_MINOR);
    EXPECT_EQ(info.file, kPlugins / "finite_difference.so");
}

TEST(PluginLibrary, AcceptsPluginsThatOnlyFailLaterAndCopiesParameters) {
    EXPECT_TRUE(accepted(kTestPlugins / "constructor_throws.so"));
    EXPECT_TRUE(accepted(kTestPlugins / "update_throws.so"));
    const auto echo = accepted(kTestPlugins / "setup_echo.so");
    ASSERT_TRUE(echo);
    ASSERT_EQ(echo->info().parameters.size(), 2u);
    const ParameterInfo& gain = echo->info().parameters[0];
    EXPECT_EQ(gain.name, "gain");
    EXPECT_EQ(gain.unit, "1/s");
    EXPECT_EQ(gain.default_value, 1.0);
    EXPECT_EQ(gain.min_value, 0.0);
    EXPECT_EQ(gain.max_value, 10.0);
    EXPECT_EQ(gain.documentation, "velocity = gain * position");
    EXPECT_EQ(echo->info().parameters[1].name, "offset");
    EXPECT_TRUE(echo->info().reports_variance);
}

// ABI 1.1 descriptor fields.

TEST(PluginLibrary, CopiesTheAbi11FieldsWarmupSecondsAndTuningRanges) {
    const auto library = accepted(kTestPlugins / "noise_echo.so");
    ASSERT_TRUE(library);
    const PluginInfo& info = library->info();
    EXPECT_EQ(info.abi_version_minor, 1u);
    EXPECT_EQ(info.warmup_samples, 1u);
    EXPECT_EQ(info.warmup_s, 0.25);
    EXPECT_TRUE(info.declares_tuning);
    EXPECT_FALSE(info.is_log_estimator);
    ASSERT_EQ(info.parameters.size(), 4u);
    const TuningRange expected[] = {{ESTBENCH_TUNING_LOG, 1e-3, 1e3},
                                    {ESTBENCH_TUNING_INTEGER, 2.0, 32.0},
                                    {ESTBENCH_TUNING_LINEAR, 0.1, 0.9},
                                    {ESTBENCH_TUNING_FIXED, 0.0, 0.0}};
    for (std::size_t i = 0; i < 4; ++i) {
        EXPECT_EQ(info.parameters[i].tuning.scale, expected[i].scale) << i;
        EXPECT_EQ(info.parameters[i].tuning.low, expected[i].low) << i;
        EXPECT_EQ(info.parameters[i].tuning.high, expected[i].high) << i;
    }
}

TEST(PluginLibrary, AnSdkPluginWithoutTuningRangesDeclaresNone) {
    const auto library = accepted(kTestPlugins / "setup_echo.so");
    ASSERT_TRUE(library);
    EXPECT_FALSE(library->info().declares_tuning);
    EXPECT_EQ(library->info().warmup_s, 0.0);
    for (const ParameterInfo& p : library->info().parameters)
        EXPECT_EQ(p.tuning.scale, ESTBENCH_TUNING_FIXED) << p.name;
}

TEST(PluginLibrary, AcceptsALogEstimatorAndTheSdkMakesItNonCausal) {
    const auto library = accepted(kTestPlugins / "log_echo.so");
    ASSERT_TRUE(library);
    EXPECT_TRUE(library->info().is_log_estimator);
    EXPECT_FALSE(library->info().is_causal);  // it said causal; the SDK forces 0
}

TEST(PluginLibrary, ReadsNoFieldPastStructSize) {
    // short_struct_size is 1.0-sized; past its end lie a negative warm-up, an invalid tuning
    // range and an estimate_log that aborts if called. None of them may count.
    const auto library = accepted(kTestPlugins / "short_struct_size.so");
    ASSERT_TRUE(library);
    const PluginInfo& info = library->info();
    EXPECT_EQ(info.warmup_s, 0.0);
    EXPECT_FALSE(info.declares_tuning);
    EXPECT_EQ(info.parameters.at(0).tuning.scale, ESTBENCH_TUNING_FIXED);
    EXPECT_FALSE(info.is_log_estimator);
    EXPECT_TRUE(info.is_causal);
}

TEST(PluginLibrary, RefusesATuningRangeOutsideTheParameterRange) {
    const std::string reason = refusal(kTestPlugins / "bad_tuning_range.so");
    EXPECT_NE(reason.find("invalid descriptor: parameter 'window_s': linear tuning range "
                          "[1e-04, 0.5] is not inside its allowed range [0.001, 1]"),
              std::string::npos)
        << reason;
}

TEST(PluginLibrary, RefusesALogTuningRangeThatReachesZero) {
    const std::string reason = refusal(kTestPlugins / "bad_log_tuning.so");
    EXPECT_NE(reason.find("parameter 'window_s': log tuning range [0, 0.5] needs low > 0"),
              std::string::npos)
        << reason;
}

TEST(PluginLibrary, RefusesAWholeLogEntryPointOnACausalEstimator) {
    const std::string reason = refusal(kTestPlugins / "causal_log_estimator.so");
    EXPECT_NE(reason.find("declares estimate_log"), std::string::npos) << reason;
    EXPECT_NE(reason.find("must set is_causal = 0"), std::string::npos) << reason;
}

}  // namespace
}  // namespace estbench
