// CPU cost of the causal estimators beyond the paper (savitzky_golay, alpha_beta_gamma,
// butterworth_difference, levant_differentiator), with kalman beside them for scale: one
// EstimatorInstance::update of 6 joints per iteration, as the harness calls it, on a noisy sine
// (uniform noise d = 0.026 rad) at 50 Hz, 1 kHz and 10 kHz; counter ns_per_joint_sample.
//
//   update/<plugin>[_<setting>]/<rate>Hz
//
// Run: build/bin/benchmarks/causal_estimator_benchmarks (usual Google Benchmark flags).
#include "plugin_host/estimator_instance.hpp"
#include "plugin_host/parameter_values.hpp"
#include "plugin_host/plugin_catalog.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace estbench;

constexpr std::size_t kJoints = 6;
constexpr double kNoiseBound_rad = 0.026;

// Positions [sample][joint] of 2 s of a 0.5 Hz sine (one period: the table wraps smoothly),
// replayed cyclically with ever-increasing times.
struct PositionTable {
    double period_s = 0.0;
    std::size_t samples = 0;
    std::vector<double> rows;
    const double* row(std::size_t k) const { return rows.data() + (k % samples) * kJoints; }
};

PositionTable noisy_sine(double rate_hz) {
    PositionTable table;
    table.period_s = 1.0 / rate_hz;
    table.samples = static_cast<std::size_t>(std::lround(2.0 * rate_hz));
    std::mt19937_64 rng(2024);
    for (std::size_t k = 0; k < table.samples; ++k) {
        const double t = static_cast<double>(k) * table.period_s;
        for (std::size_t c = 0; c < kJoints; ++c) {
            const double u = static_cast<double>(rng() >> 11) * 0x1p-53;
            table.rows.push_back((0.5 + 0.1 * static_cast<double>(c)) *
                                     std::sin(std::numbers::pi * t + static_cast<double>(c)) +
                                 kNoiseBound_rad * (2.0 * u - 1.0));
        }
    }
    return table;
}

struct Case {
    std::shared_ptr<const PluginLibrary> plugin;
    std::map<std::string, double> settings;
    std::shared_ptr<const PositionTable> table;
};

void run_case(benchmark::State& state, const Case& c) {
    EstimatorSetup setup;
    setup.joint_count = kJoints;
    setup.nominal_period_s = c.table->period_s;
    setup.sensor.noise_bound_rad = kNoiseBound_rad;
    setup.parameter_values = resolve_parameters(c.plugin->info(), c.settings);
    EstimatorInstance estimator(c.plugin, setup);
    const PositionTable& table = *c.table;
    std::size_t k = 0;
    double t = 0.0;
    // Warm up outside the timed loop: windows full, several window recomputations done.
    for (; k < std::max<std::size_t>(table.samples, 20000); ++k, t += table.period_s)
        estimator.update(t, {table.row(k), kJoints});
    for (auto _ : state) {
        const EstimateView out = estimator.update(t, {table.row(k), kJoints});
        benchmark::DoNotOptimize(out.velocity_rad_s.data());
        ++k;
        t += table.period_s;
    }
    benchmark::ClobberMemory();
    using benchmark::Counter;
    state.counters["ns_per_joint_sample"] =
        Counter(kJoints * 1e-9, Counter::kIsIterationInvariantRate | Counter::kInvert);
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const PluginCatalog catalog = PluginCatalog::discover({ESTBENCH_PLUGIN_DIR});
    struct Config {
        std::string name, id;
        std::map<std::string, double> settings;
    };
    const std::vector<Config> configs = {
        {"kalman", "kalman", {}},
        {"alpha_beta_gamma", "alpha_beta_gamma", {}},
        {"butterworth_difference", "butterworth_difference", {}},
        {"levant_differentiator", "levant_differentiator", {}},
        {"savitzky_golay_order2_0.2s", "savitzky_golay", {{"order", 2}, {"window_s", 0.2}}},
        {"savitzky_golay_order3_0.2s", "savitzky_golay", {{"order", 3}, {"window_s", 0.2}}},
        {"savitzky_golay_order3_0.05s", "savitzky_golay", {{"order", 3}, {"window_s", 0.05}}},
    };
    for (const Config& config : configs)
        if (!catalog.find(config.id)) {
            std::cerr << "causal_estimator_benchmarks: plugin '" << config.id << "' not found in "
                      << ESTBENCH_PLUGIN_DIR << " (found: " << catalog.id_list() << ")\n";
            return 1;
        }
    for (double rate_hz : {50.0, 1000.0, 10000.0}) {
        auto table = std::make_shared<const PositionTable>(noisy_sine(rate_hz));
        const std::string rate = std::to_string(static_cast<int>(rate_hz)) + "Hz";
        for (const Config& config : configs) {
            const Case c{catalog.find(config.id), config.settings, table};
            benchmark::RegisterBenchmark(("update/" + config.name + "/" + rate).c_str(),
                                         [c](benchmark::State& state) { run_case(state, c); });
        }
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
