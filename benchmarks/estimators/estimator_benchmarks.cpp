// CPU cost of every estimator plugin's update, called through the host's EstimatorInstance as
// the harness calls it: one sample of 6 joints per iteration, no I/O in the timed loop.
//
//   update/<plugin>/<rate>Hz       noisy signal (sine + uniform noise, d = 0.026 rad) at 50 Hz,
//                                  1 kHz and 10 kHz; counter ns_per_joint_sample
//   update/<kalman>_recursion/...  the Kalman family with steady_state = 0 (full recursion)
//   worst_case/<foaw>/...cap<n>    FOAW at its window cap: a noise-free straight line, so
//                                  every velocity window and every acceleration window passes;
//                                  counters ns_per_joint_sample and ns_per_window_step (2 n
//                                  windows per joint-sample: n for velocity, n for acceleration)
//   worst_case_curved/<bestfit>/cap<n>  the same on a slow noise-free sine: every window still
//                                  passes, and the window's points lie on a convex curve, so
//                                  the incremental best-fit's hulls hold every point (its
//                                  longest searches); caps 16, 64 and 256
//   quantized/<foaw>/1000Hz        encoder-like data (noise-free sine rounded to 2^-12 rad,
//                                  d = half a step): band-edge ties reach the plain fallback
//
// Run: scripts/benchmark.sh (JSON into build/benchmarks/), or the binary with the usual
// Google Benchmark flags.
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
#include <tuple>
#include <vector>

namespace {

using namespace estbench;

constexpr std::size_t kJoints = 6;
constexpr double kNoiseBound_rad = 0.026;
constexpr double kSignalDuration_s = 2.0;  // one period of the 0.5 Hz sine: the table wraps smoothly

// Positions, row-major [sample][joint], replayed cyclically with ever-increasing times.
struct PositionTable {
    double period_s = 0.0;
    std::size_t samples = 0;
    std::vector<double> rows;
    const double* row(std::size_t k) const { return rows.data() + (k % samples) * kJoints; }
};

PositionTable noisy_sine(double rate_hz) {
    PositionTable table;
    table.period_s = 1.0 / rate_hz;
    table.samples = static_cast<std::size_t>(std::lround(kSignalDuration_s * rate_hz));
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

// A straight line per joint; replayed with increasing times it stays one line only within a
// table, so the table is long (400 s: 20,000 samples at 50 Hz, 1.3 % of them within a cap of
// 256 after the wrap) and the time-per-iteration covers mostly full windows.
constexpr double kWorstCaseTable_s = 400.0;

PositionTable straight_lines(double rate_hz) {
    PositionTable table;
    table.period_s = 1.0 / rate_hz;
    table.samples = static_cast<std::size_t>(std::lround(kWorstCaseTable_s * rate_hz));
    for (std::size_t k = 0; k < table.samples; ++k)
        for (std::size_t c = 0; c < kJoints; ++c)
            table.rows.push_back(0.1 * static_cast<double>(c) +
                                 0.3 * static_cast<double>(k) * table.period_s);
    return table;
}

// One period of a slow sine per joint over the whole table (it wraps smoothly): curvature
// <= 2.5e-4 rad/s^2, so over a 5.12 s window (cap 256 at 50 Hz) every sample stays within
// 1e-3 rad of the least-squares line, far inside d.
PositionTable slow_sines(double rate_hz) {
    PositionTable table;
    table.period_s = 1.0 / rate_hz;
    table.samples = static_cast<std::size_t>(std::lround(kWorstCaseTable_s * rate_hz));
    const double omega = 2.0 * std::numbers::pi / kWorstCaseTable_s;
    for (std::size_t k = 0; k < table.samples; ++k)
        for (std::size_t c = 0; c < kJoints; ++c)
            table.rows.push_back((0.5 + 0.1 * static_cast<double>(c)) *
                                 std::sin(omega * static_cast<double>(k) * table.period_s +
                                          static_cast<double>(c)));
    return table;
}

PositionTable quantized_sine(double rate_hz, double step_rad) {
    PositionTable table;
    table.period_s = 1.0 / rate_hz;
    table.samples = static_cast<std::size_t>(std::lround(kSignalDuration_s * rate_hz));
    for (std::size_t k = 0; k < table.samples; ++k) {
        const double t = static_cast<double>(k) * table.period_s;
        for (std::size_t c = 0; c < kJoints; ++c)
            table.rows.push_back(step_rad *
                                 std::round((0.5 + 0.1 * static_cast<double>(c)) *
                                            std::sin(std::numbers::pi * t + static_cast<double>(c)) / step_rad));
    }
    return table;
}

struct Case {
    std::shared_ptr<const PluginLibrary> plugin;
    std::map<std::string, double> settings;
    SensorDescription sensor;
    std::shared_ptr<const PositionTable> table;
    double window_steps_per_joint_sample = 0.0;  // 0: no window counter
};

void run_case(benchmark::State& state, const Case& c) {
    EstimatorSetup setup;
    setup.joint_count = kJoints;
    setup.nominal_period_s = c.table->period_s;
    setup.sensor = c.sensor;
    setup.parameter_values = resolve_parameters(c.plugin->info(), c.settings);
    EstimatorInstance estimator(c.plugin, setup);
    const PositionTable& table = *c.table;
    // Warm up outside the timed loop: filter at steady state, windows full.
    std::size_t k = 0;
    double t = 0.0;
    for (; k < std::min<std::size_t>(table.samples, 20000); ++k, t += table.period_s)
        estimator.update(t, {table.row(k), kJoints});
    // The timed loop walks the rows with a compare, not table.row()'s division (~2 ns).
    const double* row = table.row(k);
    const double* const first_row = table.rows.data();
    const double* const past_last_row = first_row + table.samples * kJoints;
    for (auto _ : state) {
        const EstimateView out = estimator.update(t, {row, kJoints});
        benchmark::DoNotOptimize(out.velocity_rad_s.data());
        row += kJoints;
        if (row == past_last_row) row = first_row;
        t += table.period_s;
    }
    benchmark::ClobberMemory();
    using benchmark::Counter;
    const auto per = Counter::kIsIterationInvariantRate | Counter::kInvert;
    // Value x iterations / time, inverted: seconds per unit; the 1e-9 makes it nanoseconds.
    state.counters["ns_per_joint_sample"] = Counter(kJoints * 1e-9, per);
    if (c.window_steps_per_joint_sample > 0.0)
        state.counters["ns_per_window_step"] =
            Counter(kJoints * c.window_steps_per_joint_sample * 1e-9, per);
}

void register_case(const std::string& name, Case c) {
    benchmark::RegisterBenchmark(name.c_str(), [c](benchmark::State& state) { run_case(state, c); });
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    const PluginCatalog catalog = PluginCatalog::discover({ESTBENCH_PLUGIN_DIR});
    const std::vector<std::string> ids = {
        "finite_difference", "kalman",           "kalman_cv",       "kalman_cj",
        "kalman_adaptive",   "foaw_endfit",      "foaw_bestfit",    "alpha_beta_gamma",
        "butterworth_difference", "levant_differentiator", "savitzky_golay"};
    for (const std::string& id : ids)
        if (!catalog.find(id)) {
            std::cerr << "estimator_benchmarks: plugin '" << id << "' not found in "
                      << ESTBENCH_PLUGIN_DIR << " (found: " << catalog.id_list() << ")\n";
            return 1;
        }
    SensorDescription paper_sensor;
    paper_sensor.noise_bound_rad = kNoiseBound_rad;
    paper_sensor.noise_kind = ESTBENCH_NOISE_UNIFORM;
    paper_sensor.noise_std_rad = kNoiseBound_rad / std::sqrt(3.0);

    for (double rate_hz : {50.0, 1000.0, 10000.0}) {
        auto table = std::make_shared<const PositionTable>(noisy_sine(rate_hz));
        const std::string rate = std::to_string(static_cast<int>(rate_hz)) + "Hz";
        for (const std::string& id : ids)
            register_case("update/" + id + "/" + rate, {catalog.find(id), {}, paper_sensor, table});
        register_case("update/kalman_white_jerk/" + rate,
                      {catalog.find("kalman"), {{"noise_model", 1}}, paper_sensor, table});
        // Savitzky-Golay's cost grows with its order and, below order + 1 samples per window,
        // takes its slow path.
        for (const auto& [name, order, window_s] :
             {std::tuple{"order2_0.2s", 2.0, 0.2}, std::tuple{"order3_0.2s", 3.0, 0.2},
              std::tuple{"order3_0.05s", 3.0, 0.05}})
            register_case("update/savitzky_golay_" + std::string(name) + "/" + rate,
                          {catalog.find("savitzky_golay"), {{"order", order}, {"window_s", window_s}},
                           paper_sensor, table});
        // The Kalman family without the Riccati steady state: the full recursion every step.
        for (const char* id : {"kalman_cv", "kalman", "kalman_cj"})
            register_case("update/" + std::string(id) + "_recursion/" + rate,
                          {catalog.find(id), {{"steady_state", 0}}, paper_sensor, table});
    }

    auto line = std::make_shared<const PositionTable>(straight_lines(50.0));
    auto curved = std::make_shared<const PositionTable>(slow_sines(50.0));
    for (double cap : {16.0, 64.0, 256.0}) {
        const std::string suffix = "cap" + std::to_string(static_cast<int>(cap));
        const double steps = 2.0 * cap;
        for (double test : {0.0, 1.0}) {
            const std::string name = test == 0.0 ? "foaw_bestfit" : "foaw_bestfit_anchored";
            register_case("worst_case_curved/" + name + "/" + suffix,
                          {catalog.find("foaw_bestfit"), {{"window_max", cap}, {"band_test", test}},
                           paper_sensor, curved, steps});
            register_case("worst_case/" + name + "_plain/" + suffix,
                          {catalog.find("foaw_bestfit"),
                           {{"window_max", cap}, {"band_test", test}, {"algorithm", 1}},
                           paper_sensor, line, steps});
        }
        register_case("worst_case/foaw_endfit/" + suffix,
                      {catalog.find("foaw_endfit"), {{"window_max", cap}}, paper_sensor, line, steps});
        register_case("worst_case/foaw_endfit_plain/" + suffix,
                      {catalog.find("foaw_endfit"), {{"window_max", cap}, {"algorithm", 1}},
                       paper_sensor, line, steps});
        register_case("worst_case/foaw_bestfit/" + suffix,
                      {catalog.find("foaw_bestfit"), {{"window_max", cap}}, paper_sensor, line, steps});
        register_case("worst_case/foaw_bestfit_anchored/" + suffix,
                      {catalog.find("foaw_bestfit"), {{"window_max", cap}, {"band_test", 1}},
                       paper_sensor, line, steps});
    }

    const double step_rad = 0x1p-12;
    SensorDescription encoder;
    encoder.noise_bound_rad = 0.0;
    encoder.quantization_step_rad = step_rad;  // band d = step / 2
    encoder.noise_kind = ESTBENCH_NOISE_NONE;
    encoder.noise_std_rad = 0.0;
    auto quantized = std::make_shared<const PositionTable>(quantized_sine(1000.0, step_rad));
    register_case("quantized/foaw_endfit/1000Hz", {catalog.find("foaw_endfit"), {}, encoder, quantized});
    register_case("quantized/foaw_endfit_plain/1000Hz",
                  {catalog.find("foaw_endfit"), {{"algorithm", 1}}, encoder, quantized});
    register_case("quantized/foaw_bestfit/1000Hz", {catalog.find("foaw_bestfit"), {}, encoder, quantized});
    register_case("quantized/foaw_bestfit_plain/1000Hz",
                  {catalog.find("foaw_bestfit"), {{"algorithm", 1}}, encoder, quantized});

    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
