// What a sensor model declares to estimators, and the checks of its values.
#include "sensor/sensor_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace estbench {

namespace {

std::string number_text(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.10g", value);
    return text;
}

std::string sensor_label(const SensorModel& sensor) {
    return "sensor '" + (sensor.name.empty() ? std::string("(unnamed)") : sensor.name) + "'";
}

}  // namespace

std::optional<double> SensorModel::declared_noise_bound_rad() const {
    switch (noise) {
        case NoiseKind::uniform: return noise_bound_rad;
        case NoiseKind::gaussian: return 3.0 * noise_sigma_rad;
        case NoiseKind::none: break;
    }
    return std::nullopt;
}

std::optional<double> SensorModel::declared_quantization_step_rad() const {
    if (quantization_step_rad.empty()) return std::nullopt;
    return *std::max_element(quantization_step_rad.begin(), quantization_step_rad.end());
}

double quantization_step_rad(const SensorModel& sensor, std::size_t joint) {
    const auto& steps = sensor.quantization_step_rad;
    if (steps.empty()) return 0.0;
    return steps.size() == 1 ? steps.front() : steps.at(joint);
}

void validate_sensor_model(const SensorModel& sensor, std::size_t joint_count, double rate_hz) {
    const std::string label = sensor_label(sensor);
    const auto fail = [&](const std::string& what) { throw SensorModelError(label + ": " + what); };
    if (sensor.noise == NoiseKind::uniform &&
        !(std::isfinite(sensor.noise_bound_rad) && sensor.noise_bound_rad >= 0.0))
        fail("noise bound " + number_text(sensor.noise_bound_rad) +
             " rad: expected a finite number >= 0");
    if (sensor.noise == NoiseKind::gaussian &&
        !(std::isfinite(sensor.noise_sigma_rad) && sensor.noise_sigma_rad >= 0.0))
        fail("noise sigma " + number_text(sensor.noise_sigma_rad) +
             " rad: expected a finite number >= 0");
    for (double step : sensor.quantization_step_rad)
        if (!(std::isfinite(step) && step > 0.0))
            fail("quantization step " + number_text(step) + " rad: expected a finite number > 0");
    const std::size_t steps = sensor.quantization_step_rad.size();
    if (joint_count > 0 && steps > 1 && steps != joint_count)
        fail("quantization has " + std::to_string(steps) + " steps for " +
             std::to_string(joint_count) + " joints: expected one step for all or one per joint");
    if (!(sensor.drop_probability >= 0.0 && sensor.drop_probability < 1.0))
        fail("drop probability " + number_text(sensor.drop_probability) +
             ": expected a number in [0, 1)");
    if (!(std::isfinite(sensor.drop_burst_mean_samples) && sensor.drop_burst_mean_samples >= 1.0))
        fail("drop burst mean " + number_text(sensor.drop_burst_mean_samples) +
             " samples: expected a finite number >= 1");
    if (!(std::isfinite(sensor.timestamp_jitter_s) && sensor.timestamp_jitter_s >= 0.0))
        fail("timestamp jitter " + number_text(sensor.timestamp_jitter_s) +
             " s: expected a finite number >= 0");
    if (rate_hz > 0.0 && !(sensor.timestamp_jitter_s < 0.5 / rate_hz))
        fail("timestamp jitter " + number_text(sensor.timestamp_jitter_s) + " s at " +
             number_text(rate_hz) + " Hz: expected less than half the sample period (" +
             number_text(0.5 / rate_hz) + " s), so that timestamps stay in order");
}

}  // namespace estbench
