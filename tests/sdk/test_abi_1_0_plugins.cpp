// Backward compatibility of ABI 1.1: plugins compiled against the frozen ABI 1.0 headers
// (tests/sdk/abi_1_0) load in this host, which reads none of the 1.1 fields from them, and give
// outputs bit-identical to the same sources compiled against the current headers, on a log
// with irregular steps and gaps and with every 1.1 sensor field set.
#include "estimation/run_estimator.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

namespace estbench {
namespace {

const std::filesystem::path kFrozen = ESTBENCH_ABI_1_0_PLUGIN_DIR;
const std::filesystem::path kPlugins = ESTBENCH_PLUGIN_DIR;
const std::filesystem::path kTestPlugins = ESTBENCH_TEST_PLUGIN_DIR;

std::shared_ptr<const PluginLibrary> load(const std::filesystem::path& file) {
    auto opened = PluginLibrary::open(file);
    if (auto* refused = std::get_if<RefusedPlugin>(&opened)) {
        ADD_FAILURE() << file << " refused: " << refused->reason;
        return nullptr;
    }
    return std::get<std::shared_ptr<const PluginLibrary>>(opened);
}

// Three joints of smooth motion at irregular times with two gaps.
PositionLog irregular_log_with_gaps() {
    PositionLog log;
    log.joint_names = default_joint_names(3);
    log.position_rad.joint_count = 3;
    double t = 0.1;
    for (std::size_t k = 0; k < 300; ++k) {
        const std::uint32_t missed = (k == 50) ? 3 : (k == 200) ? 1 : 0;
        t += 0.01 * (1.0 + missed) * (1.0 + 0.3 * std::sin(1.7 * static_cast<double>(k)));
        log.time_s.push_back(t);
        log.missed_samples.push_back(missed);
        for (std::size_t j = 0; j < 3; ++j)
            log.position_rad.data.push_back(std::sin((1.0 + static_cast<double>(j)) * t) +
                                            0.001 * std::cos(91.0 * t));
    }
    return log;
}

EstimatorSetup full_setup(std::vector<double> parameters) {
    EstimatorSetup setup;
    setup.joint_count = 3;
    setup.nominal_period_s = 0.01;
    setup.sensor.noise_bound_rad = 0.03;
    setup.sensor.quantization_step_rad = 0.001;
    setup.sensor.noise_kind = ESTBENCH_NOISE_GAUSSIAN;
    setup.sensor.noise_std_rad = 0.01;
    setup.parameter_values = std::move(parameters);
    return setup;
}

bool same_bits(const JointMatrix& a, const JointMatrix& b) {
    return a.joint_count == b.joint_count && a.data.size() == b.data.size() &&
           std::memcmp(a.data.data(), b.data.data(), a.data.size() * sizeof(double)) == 0;
}

void expect_bit_identical(const EstimationRun& frozen, const EstimationRun& current) {
    ASSERT_TRUE(frozen.ok()) << frozen.failure->message;
    ASSERT_TRUE(current.ok()) << current.failure->message;
    const KinematicSeries& a = frozen.estimates;
    const KinematicSeries& b = current.estimates;
    ASSERT_EQ(a.time_s, b.time_s);
    EXPECT_TRUE(same_bits(a.position_rad, b.position_rad));
    EXPECT_TRUE(same_bits(a.velocity_rad_s, b.velocity_rad_s));
    EXPECT_TRUE(same_bits(a.acceleration_rad_s2, b.acceleration_rad_s2));
    EXPECT_TRUE(same_bits(a.position_variance, b.position_variance));
    EXPECT_TRUE(same_bits(a.velocity_variance, b.velocity_variance));
    EXPECT_TRUE(same_bits(a.acceleration_variance, b.acceleration_variance));
}

TEST(Abi10Plugins, LoadAsAbi10WithNoneOfThe11Fields) {
    for (const char* name : {"finite_difference.so", "setup_echo.so"}) {
        const auto library = load(kFrozen / name);
        ASSERT_TRUE(library) << name;
        const PluginInfo& info = library->info();
        EXPECT_EQ(info.abi_version_major, 1u) << name;
        EXPECT_EQ(info.abi_version_minor, 0u) << name << ": not built from the frozen header";
        EXPECT_LT(library->descriptor().struct_size, sizeof(estbench_descriptor)) << name;
        EXPECT_EQ(info.warmup_s, 0.0) << name;
        EXPECT_FALSE(info.declares_tuning) << name;
        EXPECT_FALSE(info.is_log_estimator) << name;
        for (const ParameterInfo& p : info.parameters)
            EXPECT_EQ(p.tuning.scale, ESTBENCH_TUNING_FIXED) << name << " " << p.name;
    }
}

TEST(Abi10Plugins, FiniteDifferenceGivesBitIdenticalOutputs) {
    const auto frozen = load(kFrozen / "finite_difference.so");
    const auto current = load(kPlugins / "finite_difference.so");
    ASSERT_TRUE(frozen && current);
    EXPECT_EQ(current->info().abi_version_minor, ESTBENCH_ABI_VERSION_MINOR);
    EXPECT_EQ(frozen->info().warmup_samples, current->info().warmup_samples);
    const PositionLog log = irregular_log_with_gaps();
    EstimatorInstance a(frozen, full_setup({}));
    EstimatorInstance b(current, full_setup({}));
    expect_bit_identical(run_estimator(a, log), run_estimator(b, log));
}

TEST(Abi10Plugins, SetupEchoSeesTheSameParametersSensorPeriodAndGaps) {
    const auto frozen = load(kFrozen / "setup_echo.so");
    const auto current = load(kTestPlugins / "setup_echo.so");
    ASSERT_TRUE(frozen && current);
    const PositionLog log = irregular_log_with_gaps();
    EstimatorInstance a(frozen, full_setup({2.5, 0.125}));
    EstimatorInstance b(current, full_setup({2.5, 0.125}));
    const EstimationRun from_frozen = run_estimator(a, log);
    expect_bit_identical(from_frozen, run_estimator(b, log));
    // And what it echoes is what the host was given (the comparison is not between two
    // equally wrong answers): gaps, noise bound, quantization step + offset, period.
    const KinematicSeries& e = from_frozen.estimates;
    EXPECT_EQ(e.position_variance.row(50)[0], 3.0);
    EXPECT_EQ(e.position_variance.row(51)[0], 0.0);
    EXPECT_EQ(e.velocity_variance.row(0)[2], 0.03);
    EXPECT_EQ(e.acceleration_variance.row(0)[1], 0.001 + 0.125);
    EXPECT_EQ(e.acceleration_rad_s2.row(7)[0], 0.01);
    EXPECT_EQ(e.velocity_rad_s.row(9)[1], 2.5 * log.position_rad.row(9)[1]);
}

}  // namespace
}  // namespace estbench
