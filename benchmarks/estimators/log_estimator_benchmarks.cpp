// CPU cost of the whole-log estimator plugins (ABI 1.1 estimate_log), called through the host's
// EstimatorInstance as the harness calls it: one estimate_log call over a 10 s log of 6 joints
// per iteration (output buffers allocated once, outside the timed loop), reported as
// ns_per_joint_sample = call time / (samples * joints), the harness's own definition.
//
//   log/savitzky_golay_centred/w<ms>_p<order>/<rate>Hz   noisy sine (uniform noise,
//                                  d = 0.026 rad) at 50 Hz, 1 kHz and 10 kHz
//   log/kalman_rts/order<n>/<rate>Hz   the Kalman family's RTS smoother, orders 2-4, same logs
//
// Run: the binary with the usual Google Benchmark flags.
#include "plugin_host/estimator_instance.hpp"
#include "plugin_host/parameter_values.hpp"
#include "plugin_host/plugin_catalog.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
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
constexpr double kLogDuration_s = 10.0;

struct Log {
    double period_s = 0.0;
    std::vector<double> time_s;
    std::vector<double> position_rad;  // sample-major
    std::vector<std::uint32_t> missed;
};

Log noisy_sine(double rate_hz) {
    Log log;
    log.period_s = 1.0 / rate_hz;
    const auto samples = static_cast<std::size_t>(std::lround(kLogDuration_s * rate_hz));
    std::mt19937_64 rng(2024);
    for (std::size_t k = 0; k < samples; ++k) {
        const double t = static_cast<double>(k) * log.period_s;
        log.time_s.push_back(t);
        log.missed.push_back(0);
        for (std::size_t c = 0; c < kJoints; ++c) {
            const double u = static_cast<double>(rng() >> 11) * 0x1p-53;
            log.position_rad.push_back((0.5 + 0.1 * static_cast<double>(c)) *
                                           std::sin(std::numbers::pi * t + static_cast<double>(c)) +
                                       kNoiseBound_rad * (2.0 * u - 1.0));
        }
    }
    return log;
}

void run_case(benchmark::State& state, std::shared_ptr<const PluginLibrary> plugin,
              std::map<std::string, double> settings, std::shared_ptr<const Log> log) {
    EstimatorSetup setup;
    setup.joint_count = kJoints;
    setup.nominal_period_s = log->period_s;
    setup.sensor.noise_bound_rad = kNoiseBound_rad;
    setup.sensor.noise_kind = ESTBENCH_NOISE_UNIFORM;
    setup.sensor.noise_std_rad = kNoiseBound_rad / std::sqrt(3.0);
    setup.parameter_values = resolve_parameters(plugin->info(), settings);
    EstimatorInstance estimator(plugin, setup);
    const std::size_t samples = log->time_s.size();
    LogEstimates out = LogEstimates::unwritten(samples, kJoints, plugin->info().reports_variance);
    for (auto _ : state) {
        estimator.estimate_log(log->time_s, log->position_rad, log->missed, out);
        benchmark::DoNotOptimize(out.velocity_rad_s.data());
        benchmark::ClobberMemory();
    }
    using benchmark::Counter;
    const auto per = Counter::kIsIterationInvariantRate | Counter::kInvert;
    state.counters["ns_per_joint_sample"] =
        Counter(static_cast<double>(samples * kJoints) * 1e-9, per);
    state.counters["samples"] = static_cast<double>(samples);
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const PluginCatalog catalog = PluginCatalog::discover({ESTBENCH_PLUGIN_DIR});
    const std::string id = "savitzky_golay_centred";
    const auto plugin = catalog.find(id);
    const auto smoother = catalog.find("kalman_rts");
    if (!plugin || !smoother) {
        std::cerr << "log_estimator_benchmarks: plugins '" << id << "' and 'kalman_rts' are needed in "
                  << ESTBENCH_PLUGIN_DIR << " (found: " << catalog.id_list() << ")\n";
        return 1;
    }
    for (double rate_hz : {50.0, 1000.0, 10000.0}) {
        auto log = std::make_shared<const Log>(noisy_sine(rate_hz));
        const std::string rate = std::to_string(static_cast<int>(rate_hz)) + "Hz";
        for (double window_s : {0.05, 0.2})
            for (double order : {2.0, 3.0}) {
                const std::string name = "log/" + id + "/w" +
                                         std::to_string(std::lround(window_s * 1000)) + "ms_p" +
                                         std::to_string(static_cast<int>(order)) + "/" + rate;
                benchmark::RegisterBenchmark(
                    name.c_str(), [=](benchmark::State& state) {
                        run_case(state, plugin, {{"window_s", window_s}, {"order", order}}, log);
                    })->Unit(benchmark::kMillisecond);
            }
        for (double order : {2.0, 3.0, 4.0}) {
            const std::string name =
                "log/kalman_rts/order" + std::to_string(static_cast<int>(order)) + "/" + rate;
            benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
                run_case(state, smoother, {{"order", order}}, log);
            })->Unit(benchmark::kMillisecond);
        }
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
