// `estbench measure SCENARIO.yaml --rate HZ [sensor options] --seed N -o measured.csv`:
// simulates the scenario's truth once at a dense rate that the sampling rate divides, passes it
// through the sensor model and writes the t,q1..qN log that `estbench apply` reads, with dropped
// samples absent.
//
// The sensor: the scenario's own `sensor:` section if it has one (else an ideal sensor), replaced
// by --sensor FILE if given, then changed setting by setting by the options given.
#include "cli/commands.hpp"
#include "report/number_text.hpp"
#include "report/position_log_csv.hpp"
#include "scenario/scenario.hpp"
#include "scenario/truth_rate.hpp"
#include "sensor/sensor_model.hpp"
#include "yaml/strict_node.hpp"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <numeric>
#include <stdexcept>
#include <string>

namespace estbench::cli {

namespace {

constexpr double kTwoPi = 6.283185307179586;

struct MeasureOptions {
    std::filesystem::path scenario;
    double rate_hz = 0.0;
    std::filesystem::path sensor_file;
    std::string noise;  // none | uniform | gaussian
    double noise_bound_rad = 0.0;
    double sigma_rad = 0.0;
    double quantization_step_rad = 0.0;
    std::string encoder;  // "robot"
    double drop_probability = 0.0;
    double drop_burst_samples = 1.0;
    double jitter_s = 0.0;
    double truth_rate_hz = 0.0;
    std::uint64_t seed = 0;
    std::filesystem::path output;
    CLI::Option* noise_bound_option = nullptr;
    CLI::Option* sigma_option = nullptr;
    CLI::Option* quantization_option = nullptr;
    CLI::Option* drop_probability_option = nullptr;
    CLI::Option* drop_burst_option = nullptr;
    CLI::Option* jitter_option = nullptr;
    CLI::Option* truth_rate_option = nullptr;
};

SensorModel read_sensor_file(const std::filesystem::path& file) {
    // yaml/strict_node.hpp: a missing file with its resolved path, errors "file:line: key: what".
    const YAML::Node root = load_yaml_file(file, "sensor", nullptr);
    SensorModel sensor = parse_sensor_model(StrictNode::root(file, root, nullptr));
    if (sensor.name.empty()) sensor.name = file.stem().string();
    return sensor;
}

// The scenario's sensor, the file's, or an ideal one; then every option given on top.
SensorModel compose_sensor(const MeasureOptions& o, const Scenario& scenario) {
    SensorModel sensor;
    sensor.name = "ideal";
    if (scenario.sensor) sensor = *scenario.sensor;
    if (!o.sensor_file.empty()) sensor = read_sensor_file(o.sensor_file);

    if (*o.noise_bound_option && *o.sigma_option)
        throw std::runtime_error("--noise-bound (uniform noise) and --sigma (Gaussian noise) exclude each other");
    std::string noise = o.noise;
    if (noise.empty() && *o.noise_bound_option) noise = "uniform";
    if (noise.empty() && *o.sigma_option) noise = "gaussian";
    if (noise == "none") {
        if (*o.noise_bound_option || *o.sigma_option)
            throw std::runtime_error("--noise none takes no --noise-bound or --sigma");
        sensor.noise = NoiseKind::none;
    } else if (noise == "uniform") {
        if (*o.sigma_option) throw std::runtime_error("--noise uniform takes --noise-bound, not --sigma");
        if (!*o.noise_bound_option && sensor.noise != NoiseKind::uniform)
            throw std::runtime_error("--noise uniform needs --noise-bound RAD");
        sensor.noise = NoiseKind::uniform;
        if (*o.noise_bound_option) sensor.noise_bound_rad = o.noise_bound_rad;
    } else if (noise == "gaussian") {
        if (*o.noise_bound_option) throw std::runtime_error("--noise gaussian takes --sigma, not --noise-bound");
        if (!*o.sigma_option && sensor.noise != NoiseKind::gaussian)
            throw std::runtime_error("--noise gaussian needs --sigma RAD");
        sensor.noise = NoiseKind::gaussian;
        if (*o.sigma_option) sensor.noise_sigma_rad = o.sigma_rad;
    }

    if (*o.quantization_option) sensor.quantization_step_rad = {o.quantization_step_rad};
    if (o.encoder == "robot") {
        sensor.quantization_step_rad.clear();
        for (const JointDescription& joint : scenario.robot.joints) {
            if (!(joint.encoder_counts_per_turn > 0.0))
                throw std::runtime_error("--encoder robot: " + joint.name + " has no encoder_counts_per_turn in " +
                                         scenario.side_file.string());
            sensor.quantization_step_rad.push_back(kTwoPi / joint.encoder_counts_per_turn);
        }
    }
    if (*o.drop_probability_option) sensor.drop_probability = o.drop_probability;
    if (*o.drop_burst_option) sensor.drop_burst_mean_samples = o.drop_burst_samples;
    if (*o.jitter_option) {
        sensor.timestamp_jitter_s = o.jitter_s;
        sensor.jitter_fraction_of_period = 0.0;
    }
    if (!sensor.applies_at(o.rate_hz))
        throw std::runtime_error(sensor.places.rates + ": sensor '" + sensor.name + "' does not apply at " +
                                 number_text(o.rate_hz) + " Hz (its rates_hz do not include it)");
    validate_sensor_model(sensor, scenario.robot.joint_count(), o.rate_hz);
    return sensor;
}

int run_measure(const MeasureOptions& o) {
    if (!(std::isfinite(o.rate_hz) && o.rate_hz > 0.0))
        throw std::runtime_error("--rate must be a finite number of Hz > 0");
    const Scenario scenario = load_scenario(o.scenario);
    const SensorModel sensor = compose_sensor(o, scenario);

    double truth_rate_hz = dense_truth_rate_hz(o.rate_hz);
    if (*o.truth_rate_option) {
        if (!(std::isfinite(o.truth_rate_hz) && o.truth_rate_hz >= o.rate_hz))
            throw std::runtime_error("--truth-rate must be a finite number of Hz >= --rate");
        truth_rate_hz = o.truth_rate_hz;
        // Without jitter or interpolation every sample must fall on a report time: say so now,
        // before spending the simulation.
        const double ratio = truth_rate_hz / o.rate_hz;
        if (sensor.timestamp_jitter_s == 0.0 && !sensor.interpolate_truth &&
            std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
            throw std::runtime_error("--truth-rate " + number_text(truth_rate_hz) +
                                     " Hz is not a whole multiple of --rate " + number_text(o.rate_hz) +
                                     " Hz, so the samples would miss the truth's report times (give a "
                                     "multiple, omit --truth-rate, or use a sensor with jitter or "
                                     "interpolate_truth: true)");
    }
    const SimulationResult result = simulate_scenario(scenario, truth_rate_hz);
    spdlog::info("simulated {}: {:.3f} s of truth at {} Hz in {:.2f} s", scenario.name,
                 scenario.duration_s, truth_rate_hz, result.wall_time_s);

    const PositionLog log = measure(result.truth, sensor, o.rate_hz, o.seed);
    const std::uint64_t dropped =
        std::accumulate(log.missed_samples.begin(), log.missed_samples.end(), std::uint64_t{0});
    write_position_log_csv(o.output, log);
    spdlog::info("measured {} at {} Hz with sensor '{}' (seed {}): {} samples, {} dropped -> {}",
                 scenario.name, o.rate_hz, sensor.name, o.seed, log.sample_count(), dropped,
                 o.output.string());
    return 0;
}

}  // namespace

void register_measure_command(CLI::App& app, CommandAction& action) {
    auto o = std::make_shared<MeasureOptions>();
    CLI::App* command = app.add_subcommand(
        "measure", "Simulate a scenario and write what a position sensor reports (t, q per joint)");
    command->add_option("scenario", o->scenario, "Scenario file (YAML)")->required();
    command->add_option("--rate", o->rate_hz, "Sampling rate (Hz); samples at t = k / rate")->required();
    command->add_option("--sensor", o->sensor_file,
                        "Sensor model file (YAML, keys as in docs/sensors.md); default: the "
                        "scenario's sensor: section, else an ideal sensor");
    command->add_option("--noise", o->noise, "Noise kind: none, uniform or gaussian")
        ->check(CLI::IsMember({"none", "uniform", "gaussian"}));
    o->noise_bound_option =
        command->add_option("--noise-bound", o->noise_bound_rad, "Uniform noise on [-d, d] (rad)");
    o->sigma_option = command->add_option("--sigma", o->sigma_rad, "Gaussian noise standard deviation (rad)");
    o->quantization_option =
        command->add_option("--quantization-step", o->quantization_step_rad, "Encoder grid step, every joint (rad)");
    CLI::Option* encoder = command->add_option(
        "--encoder", o->encoder, "robot: quantize to the robot's encoder counts per turn (side file)")
        ->check(CLI::IsMember({"robot"}));
    encoder->excludes(o->quantization_option);
    o->drop_probability_option = command->add_option(
        "--drop-probability", o->drop_probability, "Chance that a burst of dropped samples starts at a sample, [0, 1)");
    o->drop_burst_option = command->add_option("--drop-burst", o->drop_burst_samples,
                                               "Mean length of a burst of dropped samples (samples, >= 1)");
    o->jitter_option = command->add_option("--jitter", o->jitter_s,
                                           "Timestamp jitter: sample instants uniform on nominal +- this (s)");
    o->truth_rate_option = command->add_option(
        "--truth-rate", o->truth_rate_hz,
        "Dense truth rate (Hz); default: the smallest multiple of --rate >= 10000");
    command->add_option("--seed", o->seed, "Random seed: the same seed gives the same bytes")->default_val(0);
    command->add_option("-o,--output", o->output, "Measured log CSV to write: t,q1..qN (s, rad)")->required();
    command->callback([&action, o] { action = [o] { return run_measure(*o); }; });
}

}  // namespace estbench::cli
