// Reading a sensor model from YAML: every documented key, and errors that name the file, the
// line and the key, and say what was expected.
#include "sensor/sensor_model.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <numbers>
#include <utility>

namespace estbench {
namespace {

SensorModel parse(const std::string& text) {
    return parse_sensor_model(YAML::Load(text), "matrix.yaml: sensors.s");
}

// The error's message, or "" when parsing succeeds.
std::string error_of(const std::string& text) {
    try {
        parse(text);
    } catch (const SensorModelError& e) {
        return e.what();
    }
    return "";
}

void expect_error(const std::string& text, std::initializer_list<const char*> parts) {
    const std::string message = error_of(text);
    ASSERT_FALSE(message.empty()) << "no error for:\n" << text;
    EXPECT_EQ(message.rfind("matrix.yaml:", 0), 0u) << message;
    EXPECT_NE(message.find(": sensors.s"), std::string::npos) << message;
    for (const char* part : parts) EXPECT_NE(message.find(part), std::string::npos) << message;
}

TEST(SensorYaml, ReadsEveryKey) {
    const SensorModel s = parse(R"(
name: jaco2_real
noise: {kind: uniform, bound_rad: 0.026}
quantization: {counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]}
drops: {probability: 0.01, burst_mean_samples: 3}
timestamp_jitter_s: 1.0e-4
interpolate_truth: true
)");
    EXPECT_EQ(s.name, "jaco2_real");
    EXPECT_EQ(s.noise, NoiseKind::uniform);
    EXPECT_EQ(s.noise_bound_rad, 0.026);
    ASSERT_EQ(s.quantization_step_rad.size(), 6u);
    EXPECT_EQ(s.quantization_step_rad[0], 2.0 * std::numbers::pi / 3686400.0);
    EXPECT_EQ(s.quantization_step_rad[5], 2.0 * std::numbers::pi / 2534400.0);
    EXPECT_EQ(s.drop_probability, 0.01);
    EXPECT_EQ(s.drop_burst_mean_samples, 3.0);
    EXPECT_EQ(s.timestamp_jitter_s, 1e-4);
    EXPECT_TRUE(s.interpolate_truth);
    EXPECT_EQ(s.declared_noise_bound_rad(), 0.026);
    EXPECT_EQ(s.declared_quantization_step_rad(), 2.0 * std::numbers::pi / 2534400.0);
}

TEST(SensorYaml, DefaultsAndShortForms) {
    const SensorModel empty = parse("{}");
    EXPECT_EQ(empty.noise, NoiseKind::none);
    EXPECT_TRUE(empty.quantization_step_rad.empty());
    EXPECT_EQ(empty.drop_probability, 0.0);
    EXPECT_EQ(empty.drop_burst_mean_samples, 1.0);
    EXPECT_EQ(empty.timestamp_jitter_s, 0.0);
    EXPECT_FALSE(empty.interpolate_truth);
    EXPECT_FALSE(empty.declared_noise_bound_rad().has_value());
    EXPECT_FALSE(empty.declared_quantization_step_rad().has_value());

    const SensorModel none = parse("{noise: none, quantization: none}");
    EXPECT_EQ(none.noise, NoiseKind::none);
    EXPECT_TRUE(none.quantization_step_rad.empty());

    const SensorModel gauss = parse(
        "{noise: {kind: gaussian, sigma_rad: 0.01}, "
        "quantization: {step_rad: 1.0e-4}, drops: {probability: 0.1}}");
    EXPECT_EQ(gauss.noise, NoiseKind::gaussian);
    EXPECT_EQ(gauss.noise_sigma_rad, 0.01);
    EXPECT_NEAR(*gauss.declared_noise_bound_rad(), 0.03, 1e-17);
    EXPECT_EQ(gauss.quantization_step_rad, std::vector<double>{1e-4});
    EXPECT_EQ(gauss.drop_burst_mean_samples, 1.0);

    const SensorModel steps = parse("{quantization: {step_rad: [1.0e-4, 2.0e-4]}}");
    EXPECT_EQ(steps.quantization_step_rad, (std::vector<double>{1e-4, 2e-4}));
    EXPECT_EQ(quantization_step_rad(steps, 1), 2e-4);
    EXPECT_EQ(quantization_step_rad(gauss, 4), 1e-4);
    EXPECT_EQ(quantization_step_rad(empty, 0), 0.0);
    EXPECT_EQ(parse("{quantization: {counts_per_turn: 4096}}").quantization_step_rad,
              std::vector<double>{2.0 * std::numbers::pi / 4096.0});
}

TEST(SensorYaml, ReadsRepeats) {
    const SensorModel s = parse("name: stale\nrepeats: {probability: 0.061, burst_mean_samples: 2.5}\n");
    EXPECT_EQ(s.repeat_probability, 0.061);
    EXPECT_EQ(s.repeat_burst_mean_samples, 2.5);
    EXPECT_EQ(s.places.repeats, "matrix.yaml:2: sensors.s.repeats");
    const SensorModel one = parse("repeats: {probability: 0.06}");
    EXPECT_EQ(one.repeat_probability, 0.06);
    EXPECT_EQ(one.repeat_burst_mean_samples, 1.0);
    const SensorModel none = parse("{}");
    EXPECT_EQ(none.repeat_probability, 0.0);
    EXPECT_EQ(none.repeat_burst_mean_samples, 1.0);
    EXPECT_TRUE(none.places.repeats.empty());
}

TEST(SensorYaml, BadRepeatsNameTheLineAndTheKey) {
    expect_error("name: a\nrepeats:\n  probability: 1.0\n",
                 {"matrix.yaml:3: sensors.s.repeats.probability: ", "expected a probability in [0, 1)",
                  "'1.0'"});
    expect_error("repeats: {probability: -0.01}",
                 {"matrix.yaml:1: sensors.s.repeats.probability: ", "[0, 1)"});
    expect_error("repeats: {probability: often}",
                 {"repeats.probability", "expected a finite number", "'often'"});
    expect_error("name: a\nrepeats:\n  probability: 0.1\n  burst_mean_samples: 0.5\n",
                 {"matrix.yaml:4: sensors.s.repeats.burst_mean_samples: ",
                  "expected a mean >= 1 (samples)", "'0.5'"});
    expect_error("repeats: {probability: 0.1, burst_mean_samples: 0}",
                 {"repeats.burst_mean_samples", ">= 1"});
    expect_error("repeats: {probability: 0.1, burst_mean: 2}",
                 {"matrix.yaml:1: sensors.s.repeats.burst_mean: unknown key",
                  "expected one of: probability, burst_mean_samples"});
    expect_error("repeats: {burst_mean_samples: 2}", {"sensors.s.repeats: ", "missing key 'probability'"});
    expect_error("repeats: 0.06", {"sensors.s.repeats: ", "expected a mapping"});
    expect_error("repeats: {probability: 0.1}\nrepeats: {probability: 0.2}\n",
                 {"matrix.yaml:2: sensors.s.repeats: given twice"});
    // A model built in code is checked when it is measured, naming the key's place when known.
    SensorModel sensor = parse("name: a\nrepeats: {probability: 0.1}\n");
    EXPECT_NO_THROW(validate_sensor_model(sensor, 6, 1000.0));
    for (const auto& [p, m] : {std::pair{1.0, 1.0}, std::pair{-0.5, 1.0}, std::pair{0.1, 0.9},
                                std::pair{0.1, std::nan("")}}) {
        sensor.repeat_probability = p;
        sensor.repeat_burst_mean_samples = m;
        try {
            validate_sensor_model(sensor, 6, 1000.0);
            FAIL() << p << " " << m;
        } catch (const SensorModelError& e) {
            EXPECT_EQ(std::string(e.what()).rfind("matrix.yaml:2: sensors.s.repeats: repeat ", 0), 0u)
                << e.what();
        }
    }
}

TEST(SensorYaml, UnknownKeysNameTheLineAndTheKey) {
    expect_error("name: a\nnosie: {kind: uniform, bound_rad: 0.1}\n",
                 {"matrix.yaml:2: sensors.s.nosie: unknown key", "expected one of: name, noise"});
    expect_error("noise:\n  kind: uniform\n  bound: 0.1\n",
                 {"matrix.yaml:3: sensors.s.noise.bound: unknown key", "bound_rad"});
    expect_error("drops: {probability: 0.1, burst_mean: 2}\n", {"matrix.yaml:1: sensors.s.drops.burst_mean"});
    expect_error("quantization: {counts: 4096}\n", {"quantization.counts", "counts_per_turn"});
    expect_error("name: a\nname: b\n", {"matrix.yaml:2: sensors.s.name: given twice"});
}

TEST(SensorYaml, AFileOfItsOwnIsNamedWithTheKeyAfterIt) {
    try {
        parse_sensor_model(YAML::Load("name: a\nnosie: 1\n"), "sensors/mine.yaml");
        FAIL() << "expected an error";
    } catch (const SensorModelError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("sensors/mine.yaml:2: nosie: ", 0),
                  0u)
            << e.what();
    }
}

TEST(SensorYaml, WrongValuesSayWhatWasExpected) {
    expect_error("noise: {kind: uniform, bound_rad: abc}",
                 {"noise.bound_rad", "expected a number >= 0 (rad)", "'abc'"});
    expect_error("noise: {kind: uniform, bound_rad: -0.1}", {"noise.bound_rad", "'-0.1'"});
    expect_error("noise: {kind: laplace, bound_rad: 0.1}",
                 {"noise.kind", "expected one of uniform, gaussian, none", "'laplace'"});
    expect_error("noise: {bound_rad: 0.1}", {"noise", "missing key 'kind'"});
    expect_error("noise: {kind: uniform}", {"missing key 'bound_rad'"});
    expect_error("noise: {kind: gaussian, bound_rad: 0.1}", {"noise.bound_rad", "sigma_rad"});
    expect_error("noise: {kind: uniform, bound_rad: .inf}", {"expected a number"});
    expect_error("noise: loud", {"noise", "expected a mapping"});
    expect_error("quantization: {counts_per_turn: 4096.5}",
                 {"quantization.counts_per_turn", "whole number of counts > 0"});
    expect_error("quantization: {counts_per_turn: [4096, 0]}",
                 {"quantization.counts_per_turn[1]", "whole number"});
    expect_error("quantization: {step_rad: 0}", {"quantization.step_rad", "step > 0"});
    expect_error("quantization: {step_rad: []}", {"quantization.step_rad", "got []"});
    expect_error("quantization: {step_rad: 1.0e-4, counts_per_turn: 4096}", {"exactly one of"});
    expect_error("quantization: {}", {"exactly one of"});
    expect_error("drops: {probability: 1.0}", {"drops.probability", "[0, 1)"});
    expect_error("drops: {burst_mean_samples: 2}", {"missing key 'probability'"});
    expect_error("drops: {probability: 0.1, burst_mean_samples: 0.5}",
                 {"drops.burst_mean_samples", ">= 1"});
    expect_error("timestamp_jitter_s: -1.0e-3", {"timestamp_jitter_s", ">= 0 (s)"});
    expect_error("interpolate_truth: maybe", {"interpolate_truth", "true or false"});
    expect_error("name: [a, b]", {"name", "expected a text"});
    expect_error("- 1\n- 2\n", {"expected a mapping"});
}

TEST(SensorYaml, ValuesTheFileCannotCheckAreCheckedAgainstTheRun) {
    SensorModel sensor = parse(
        "{name: j, timestamp_jitter_s: 0.004, "
        "quantization: {step_rad: [1.0e-4, 1.0e-4]}}");
    EXPECT_NO_THROW(validate_sensor_model(sensor, 2, 100.0));
    EXPECT_THROW(validate_sensor_model(sensor, 6, 100.0), SensorModelError);
    EXPECT_THROW(validate_sensor_model(sensor, 2, 200.0), SensorModelError);
    try {
        validate_sensor_model(sensor, 2, 125.0);
        FAIL();
    } catch (const SensorModelError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("matrix.yaml:1: sensors.s.timestamp_jitter_s: ", 0), 0u) << e.what();
    }
}

}  // namespace
}  // namespace estbench
