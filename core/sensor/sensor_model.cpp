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

double SensorModel::jitter_s_at(double rate_hz) const {
    if (jitter_fraction_of_period > 0.0 && rate_hz > 0.0) return jitter_fraction_of_period / rate_hz;
    return timestamp_jitter_s;
}

bool SensorModel::samples_on_report_times() const {
    return timestamp_jitter_s == 0.0 && jitter_fraction_of_period == 0.0 && !interpolate_truth;
}

bool SensorModel::applies_at(double rate_hz) const {
    return rates_hz.empty() || std::find(rates_hz.begin(), rates_hz.end(), rate_hz) != rates_hz.end();
}

double quantization_step_rad(const SensorModel& sensor, std::size_t joint) {
    const auto& steps = sensor.quantization_step_rad;
    if (steps.empty()) return 0.0;
    return steps.size() == 1 ? steps.front() : steps.at(joint);
}

void validate_sensor_model(const SensorModel& sensor, std::size_t joint_count, double rate_hz) {
    // "file:line: sensors.enc.quantization: what" when the place is known, else the name.
    const auto fail_at = [&](const std::string& place, const std::string& what) {
        const std::string& where = !place.empty() ? place : sensor.places.sensor;
        throw SensorModelError((where.empty() ? sensor_label(sensor) : where) + ": " + what);
    };
    const auto fail = [&](const std::string& what) { fail_at("", what); };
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
            fail_at(sensor.places.quantization,
                    "quantization step " + number_text(step) + " rad: expected a finite number > 0");
    const std::size_t steps = sensor.quantization_step_rad.size();
    if (joint_count > 0 && steps > 1 && steps != joint_count)
        fail_at(sensor.places.quantization,
                "quantization has " + std::to_string(steps) + " steps for " +
                    std::to_string(joint_count) + " joints: expected one step for all or one per joint");
    if (!(sensor.drop_probability >= 0.0 && sensor.drop_probability < 1.0))
        fail("drop probability " + number_text(sensor.drop_probability) +
             ": expected a number in [0, 1)");
    if (!(std::isfinite(sensor.drop_burst_mean_samples) && sensor.drop_burst_mean_samples >= 1.0))
        fail("drop burst mean " + number_text(sensor.drop_burst_mean_samples) +
             " samples: expected a finite number >= 1");
    if (!(sensor.repeat_probability >= 0.0 && sensor.repeat_probability < 1.0))
        fail_at(sensor.places.repeats, "repeat probability " + number_text(sensor.repeat_probability) +
                                           ": expected a number in [0, 1)");
    if (!(std::isfinite(sensor.repeat_burst_mean_samples) && sensor.repeat_burst_mean_samples >= 1.0))
        fail_at(sensor.places.repeats, "repeat burst mean " + number_text(sensor.repeat_burst_mean_samples) +
                                           " samples: expected a finite number >= 1");
    if (!(std::isfinite(sensor.timestamp_jitter_s) && sensor.timestamp_jitter_s >= 0.0))
        fail_at(sensor.places.jitter, "timestamp jitter " + number_text(sensor.timestamp_jitter_s) +
                                          " s: expected a finite number >= 0");
    if (!(std::isfinite(sensor.jitter_fraction_of_period) && sensor.jitter_fraction_of_period >= 0.0 &&
          sensor.jitter_fraction_of_period < 0.5))
        fail_at(sensor.places.jitter, "jitter fraction " + number_text(sensor.jitter_fraction_of_period) +
                                          " of the period: expected a number in [0, 0.5)");
    if (sensor.timestamp_jitter_s > 0.0 && sensor.jitter_fraction_of_period > 0.0)
        fail_at(sensor.places.jitter, "give the jitter in seconds or as a fraction of the period, not both");
    if (rate_hz > 0.0 && !(sensor.jitter_s_at(rate_hz) < 0.5 / rate_hz))
        fail_at(sensor.places.jitter,
                "timestamp jitter " + number_text(sensor.jitter_s_at(rate_hz)) + " s at " +
                    number_text(rate_hz) + " Hz: expected less than half the sample period (" +
                    number_text(0.5 / rate_hz) +
                    " s), so that sampling instants stay in order; give the jitter as "
                    "jitter_fraction_of_period, or limit the sensor's rates_hz");
    const StampModel& stamp = sensor.stamp;
    const auto finite_non_negative = [](double v) { return std::isfinite(v) && v >= 0.0; };
    if (!finite_non_negative(stamp.error_bound_s) || !finite_non_negative(stamp.delay_s) ||
        !finite_non_negative(stamp.delay_spread_s) || !(stamp.min_spacing_s > 0.0))
        fail("stamp: error_s, delay_s and delay_spread_s must be finite numbers >= 0");
    if (!(stamp.bunch_probability >= 0.0 && stamp.bunch_probability < 1.0))
        fail("stamp: bunching probability " + number_text(stamp.bunch_probability) +
             ": expected a number in [0, 1)");
    if (!(std::isfinite(stamp.bunch_mean_messages) && stamp.bunch_mean_messages >= 1.0))
        fail("stamp: bunching mean " + number_text(stamp.bunch_mean_messages) +
             " messages: expected a finite number >= 1");
    if (stamp.at == StampSource::sample &&
        (stamp.delay_s > 0.0 || stamp.delay_spread_s > 0.0 || stamp.bunch_probability > 0.0))
        fail("stamp: a transport delay or bunching changes only stamps taken at receipt (at: receipt)");
    for (double rate : sensor.rates_hz)
        if (!(std::isfinite(rate) && rate > 0.0))
            fail_at(sensor.places.rates, "rate " + number_text(rate) + " Hz: expected a rate > 0");
}

}  // namespace estbench
