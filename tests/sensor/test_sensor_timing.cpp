// Jitter as a fraction of the period, declared rates, and truncating quantization.
#include "sensor/sensor_model.hpp"
#include "sine_truth.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

namespace estbench {
namespace {

using testing::Sine;
using testing::sine_truth;

TEST(SensorTiming, JitterAsAFractionOfThePeriodScalesWithTheRate) {
    SensorModel sensor;
    sensor.jitter_fraction_of_period = 0.25;
    EXPECT_DOUBLE_EQ(sensor.jitter_s_at(50.0), 0.005);
    EXPECT_DOUBLE_EQ(sensor.jitter_s_at(1000.0), 0.00025);
    EXPECT_FALSE(sensor.samples_on_report_times());
    for (double rate : {50.0, 100.0, 1000.0}) EXPECT_NO_THROW(validate_sensor_model(sensor, 1, rate));
    const KinematicSeries truth = sine_truth({Sine{}}, 10000.0, 1.0);
    const PositionLog log = measure(truth, sensor, 1000.0, 4);
    double largest = 0.0;
    for (std::size_t k = 0; k < log.time_s.size(); ++k)
        largest = std::max(largest, std::abs(log.time_s[k] - std::round(log.time_s[k] * 1000.0) / 1000.0));
    EXPECT_LE(largest, 0.00025 + 1e-12);
    EXPECT_GT(largest, 0.0002);
    // One millisecond in seconds would break 1 kHz (half a period is 0.5 ms); as a fraction never.
    SensorModel seconds;
    seconds.timestamp_jitter_s = 0.001;
    EXPECT_THROW(validate_sensor_model(seconds, 1, 1000.0), SensorModelError);
}

TEST(SensorTiming, ASensorAppliesOnlyAtItsDeclaredRates) {
    SensorModel sensor;
    EXPECT_TRUE(sensor.applies_at(500.0));
    sensor.rates_hz = {50.0, 100.0};
    EXPECT_TRUE(sensor.applies_at(100.0));
    EXPECT_FALSE(sensor.applies_at(1000.0));
}

// Nearest rounds to the closest count; truncate takes the count at or below (floor), as an
// incremental encoder that counts the edges it has passed.
TEST(SensorTiming, TruncatingQuantizationTakesTheCountBelow) {
    Sine constant;
    constant.amplitude_rad = 0.0;
    for (const double offset : {0.00017, -0.00017}) {
        constant.offset_rad = offset;
        const KinematicSeries truth = sine_truth({constant}, 10000.0, 0.1);
        SensorModel sensor;
        sensor.quantization_step_rad = {1e-4};
        const double nearest = measure(truth, sensor, 100.0, 1).position_rad.at(0, 0);
        sensor.quantization_rounding = QuantizationRounding::truncate;
        const double truncated = measure(truth, sensor, 100.0, 1).position_rad.at(0, 0);
        EXPECT_NEAR(nearest, offset > 0 ? 2e-4 : -2e-4, 1e-18);
        EXPECT_NEAR(truncated, offset > 0 ? 1e-4 : -2e-4, 1e-18);
    }
}

// A ramp through a truncating encoder lags the truth by step/2 on average; rounding does not.
TEST(SensorTiming, TruncationBiasesThePositionByHalfAStep) {
    Sine slow;
    slow.amplitude_rad = 0.5;
    slow.frequency_hz = 0.05;  // nearly a ramp over 1 s: 0.157 rad/s, 1.6e-3 rad per sample
    const KinematicSeries truth = sine_truth({slow}, 10000.0, 1.0);
    SensorModel sensor;
    sensor.quantization_step_rad = {1e-4};
    sensor.quantization_rounding = QuantizationRounding::truncate;
    const PositionLog log = measure(truth, sensor, 1000.0, 1);
    double bias = 0.0;
    for (std::size_t k = 0; k < log.time_s.size(); ++k) bias += log.position_rad.at(k, 0) - slow.at(log.time_s[k]);
    bias /= static_cast<double>(log.time_s.size());
    EXPECT_NEAR(bias, -0.5e-4, 0.1e-4);
}

TEST(SensorTiming, TheYamlReadsTheNewKeys) {
    const SensorModel s = parse_sensor_model(YAML::Load(R"(
name: ros
quantization: {counts_per_turn: 4096, rounding: truncate}
jitter_fraction_of_period: 0.1
stamp: {at: receipt, delay_s: 0.002, delay_spread_s: 0.001, error_s: 0.0005,
        bunching: {probability: 0.01, mean_messages: 3}}
rates_hz: [50, 100, 1000]
)"), "s.yaml");
    EXPECT_EQ(s.quantization_rounding, QuantizationRounding::truncate);
    EXPECT_EQ(s.jitter_fraction_of_period, 0.1);
    EXPECT_EQ(s.stamp.at, StampSource::receipt);
    EXPECT_EQ(s.stamp.delay_s, 0.002);
    EXPECT_EQ(s.stamp.delay_spread_s, 0.001);
    EXPECT_EQ(s.stamp.error_bound_s, 0.0005);
    EXPECT_EQ(s.stamp.bunch_probability, 0.01);
    EXPECT_EQ(s.stamp.bunch_mean_messages, 3.0);
    EXPECT_EQ(s.rates_hz, (std::vector<double>{50, 100, 1000}));
}

std::string error_of(const std::string& text) {
    try {
        parse_sensor_model(YAML::Load(text), "m.yaml: sensors.s");
    } catch (const SensorModelError& e) {
        return e.what();
    }
    return "";
}

TEST(SensorTiming, BadTimingSettingsNameTheirLineAndKey) {
    EXPECT_EQ(error_of("name: a\nstamp: {delay_s: 0.001}\n").rfind("m.yaml:2: sensors.s.stamp.delay_s: ", 0), 0u)
        << error_of("name: a\nstamp: {delay_s: 0.001}\n");
    EXPECT_NE(error_of("stamp: {at: arrival}").find("m.yaml:1: sensors.s.stamp.at: expected one of sample, receipt"),
              std::string::npos);
    EXPECT_NE(error_of("timestamp_jitter_s: 0.001\njitter_fraction_of_period: 0.1\n").find("give only one of"),
              std::string::npos);
    EXPECT_NE(error_of("jitter_fraction_of_period: 0.5").find("[0, 0.5)"), std::string::npos);
    EXPECT_NE(error_of("quantization: {step_rad: 1.0e-4, rounding: down}").find("sensors.s.quantization.rounding"),
              std::string::npos);
    EXPECT_NE(error_of("a: 1\nrates_hz: [50, 50]\n").find("unknown key"), std::string::npos);
    EXPECT_NE(error_of("rates_hz: [50, 50]").find("sensors.s.rates_hz[1]: rate listed twice"), std::string::npos);
}

// Checks made against the robot or the rate name the setting's file, line and key.
TEST(SensorTiming, ChecksAgainstTheRunNameThePlace) {
    const SensorModel s = parse_sensor_model(
        YAML::Load("name: a\nquantization:\n  step_rad: [1, 2, 3, 4, 5]\ntimestamp_jitter_s: 0.001\n"),
        "m.yaml: sensors.s");
    try {
        validate_sensor_model(s, 6, 100.0);
        FAIL();
    } catch (const SensorModelError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("m.yaml:3: sensors.s.quantization: quantization has 5 steps for 6 joints", 0), 0u)
            << e.what();
    }
    try {
        validate_sensor_model(s, 5, 1000.0);
        FAIL();
    } catch (const SensorModelError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("m.yaml:4: sensors.s.timestamp_jitter_s: timestamp jitter 0.001 s at 1000 Hz", 0), 0u)
            << e.what();
    }
}

}  // namespace
}  // namespace estbench
