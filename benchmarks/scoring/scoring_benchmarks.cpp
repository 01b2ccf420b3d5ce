// The cost of the sensor model and of scoring, on the shape of one matrix run: a 15 s truth of
// six joints reported at 10 kHz (sines of 0.4 to 1.3 Hz), measured at 50 Hz .. 10 kHz with the
// paper's uniform noise (d = 0.026 rad), and backward-difference estimates of it.
//
//   measure/<rate_hz>            measure(): noise, Jaco2 quantization, drops (p = 0.01)
//   prepare_truth                ScoringTruth: the interpolator's checks, the joint-major
//                                copy and the rest intervals (once per scenario in a matrix)
//   score/<rate_hz>              score_estimates() on estimates at the truth's report times,
//                                with the truth prepared once, as a matrix's runs share it
//   score_jittered/<rate_hz>     the same with timestamp jitter of 0.2 sample periods (the
//                                truth is interpolated at every estimate's time)
//
// Run: build/bin/benchmarks/scoring_benchmarks (the usual Google Benchmark flags apply).
#include "scoring/scores.hpp"
#include "scoring/scoring_truth.hpp"
#include "sensor/sensor_model.hpp"

#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace estbench;

constexpr std::size_t kJoints = 6;
constexpr double kDuration_s = 15.0;
constexpr double kTruthRate_hz = 10000.0;

const KinematicSeries& truth() {
    static const KinematicSeries series = [] {
        const double amplitude[kJoints] = {1.0, 0.5, 0.8, 1.2, 0.3, 0.6};
        const double frequency_hz[kJoints] = {1.0, 0.7, 0.4, 1.3, 0.9, 0.5};
        KinematicSeries s;
        s.position_rad.joint_count = s.velocity_rad_s.joint_count =
            s.acceleration_rad_s2.joint_count = kJoints;
        const auto reports = static_cast<std::size_t>(kDuration_s * kTruthRate_hz) + 1;
        for (std::size_t i = 0; i < reports; ++i) {
            const double t = static_cast<double>(i) / kTruthRate_hz;
            s.time_s.push_back(t);
            for (std::size_t j = 0; j < kJoints; ++j) {
                const double w = 2.0 * std::numbers::pi * frequency_hz[j];
                const double x = w * t + 0.3 * static_cast<double>(j);
                s.position_rad.data.push_back(amplitude[j] * std::sin(x));
                s.velocity_rad_s.data.push_back(amplitude[j] * w * std::cos(x));
                s.acceleration_rad_s2.data.push_back(-amplitude[j] * w * w * std::sin(x));
            }
        }
        return s;
    }();
    return series;
}

const ScoringTruth& prepared_truth() {
    static const ScoringTruth prepared(truth());
    return prepared;
}

SensorModel paper_sensor(double jitter_s) {
    SensorModel sensor;
    sensor.name = "paper";
    sensor.noise = NoiseKind::uniform;
    sensor.noise_bound_rad = 0.026;
    sensor.timestamp_jitter_s = jitter_s;
    return sensor;
}

// Backward differences of the log (actual time steps), as the finite_difference plugin gives.
KinematicSeries backward_differences(const PositionLog& log) {
    KinematicSeries e;
    e.time_s = log.time_s;
    e.position_rad = log.position_rad;
    e.velocity_rad_s.joint_count = e.acceleration_rad_s2.joint_count = kJoints;
    e.velocity_rad_s.data.assign(log.position_rad.data.size(), 0.0);
    e.acceleration_rad_s2.data.assign(log.position_rad.data.size(), 0.0);
    for (std::size_t k = 2; k < log.sample_count(); ++k) {
        const double h1 = log.time_s[k] - log.time_s[k - 1];
        const double h2 = log.time_s[k - 1] - log.time_s[k - 2];
        for (std::size_t j = 0; j < kJoints; ++j) {
            const double v1 = (log.position_rad.at(k, j) - log.position_rad.at(k - 1, j)) / h1;
            const double v2 = (log.position_rad.at(k - 1, j) - log.position_rad.at(k - 2, j)) / h2;
            e.velocity_rad_s.data[k * kJoints + j] = v1;
            e.acceleration_rad_s2.data[k * kJoints + j] = 2.0 * (v1 - v2) / (h1 + h2);
        }
    }
    return e;
}

void measure_run(benchmark::State& state) {
    const double rate_hz = static_cast<double>(state.range(0));
    SensorModel sensor = paper_sensor(0.0);
    for (double counts : {3686400.0, 3686400.0, 3686400.0, 2534400.0, 2534400.0, 2534400.0})
        sensor.quantization_step_rad.push_back(2.0 * std::numbers::pi / counts);
    sensor.drop_probability = 0.01;
    std::uint64_t seed = 1;
    for (auto _ : state) benchmark::DoNotOptimize(measure(truth(), sensor, rate_hz, seed++));
}

void score_run(benchmark::State& state, double jitter_periods) {
    const double rate_hz = static_cast<double>(state.range(0));
    const PositionLog log = measure(truth(), paper_sensor(jitter_periods / rate_hz), rate_hz, 7);
    const KinematicSeries estimates = backward_differences(log);
    ScoringOptions options;
    options.warmup_samples = 2;
    for (auto _ : state)
        benchmark::DoNotOptimize(score_estimates(prepared_truth(), estimates, options));
    state.counters["samples"] = static_cast<double>(log.sample_count());
}

void score_on_report_times(benchmark::State& state) {
    score_run(state, 0.0);
}
void score_jittered(benchmark::State& state) {
    score_run(state, 0.2);
}

void prepare_truth(benchmark::State& state) {
    for (auto _ : state) benchmark::DoNotOptimize(ScoringTruth(truth()));
    state.SetLabel("15 s, 6 joints, 10 kHz");
}

void rates(benchmark::internal::Benchmark* b) {
    for (int rate : {50, 100, 500, 1000, 10000}) b->Arg(rate);
    b->Unit(benchmark::kMillisecond);
}

BENCHMARK(measure_run)->Name("measure")->Apply(rates);
BENCHMARK(prepare_truth)->Unit(benchmark::kMillisecond);
BENCHMARK(score_on_report_times)->Name("score")->Apply(rates);
BENCHMARK(score_jittered)->Name("score_jittered")->Apply(rates);

}  // namespace

BENCHMARK_MAIN();
