#include "matrix/run_identity.hpp"

#include "hashing/sha256.hpp"

#include <charconv>
#include <cmath>

namespace estbench {

namespace {

// Shortest text that reads back as the same double ("0.01", "1e-05", "10000").
std::string exact_number_text(double value) {
    if (std::isnan(value)) return "nan";
    char buffer[64];
    auto [ptr, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
    return error == std::errc() ? std::string(buffer, ptr) : std::string("?");
}

}  // namespace

std::string sensor_identity_text(const SensorModel& sensor) {
    std::string text = "name=" + sensor.name;
    const char* noise = sensor.noise == NoiseKind::uniform    ? "uniform"
                        : sensor.noise == NoiseKind::gaussian ? "gaussian"
                                                              : "none";
    text += ";noise=" + std::string(noise);
    text += ";noise_bound_rad=" + exact_number_text(sensor.noise_bound_rad);
    text += ";noise_sigma_rad=" + exact_number_text(sensor.noise_sigma_rad);
    text += ";quantization_step_rad=";
    for (std::size_t j = 0; j < sensor.quantization_step_rad.size(); ++j)
        text += (j ? "," : "") + exact_number_text(sensor.quantization_step_rad[j]);
    text += ";drop_probability=" + exact_number_text(sensor.drop_probability);
    text += ";drop_burst_mean_samples=" + exact_number_text(sensor.drop_burst_mean_samples);
    text += ";timestamp_jitter_s=" + exact_number_text(sensor.timestamp_jitter_s);
    text += std::string(";interpolate_truth=") + (sensor.interpolate_truth ? "true" : "false");
    // Later settings only when not their defaults, so that earlier sensors keep their run ids.
    if (sensor.quantization_rounding == QuantizationRounding::truncate) text += ";quantization_rounding=truncate";
    if (sensor.jitter_fraction_of_period != 0.0)
        text += ";jitter_fraction_of_period=" + exact_number_text(sensor.jitter_fraction_of_period);
    const StampModel& stamp = sensor.stamp;
    if (stamp.active()) {
        text += std::string(";stamp_at=") + (stamp.at == StampSource::receipt ? "receipt" : "sample");
        text += ";stamp_error_s=" + exact_number_text(stamp.error_bound_s);
        text += ";stamp_delay_s=" + exact_number_text(stamp.delay_s);
        text += ";stamp_delay_spread_s=" + exact_number_text(stamp.delay_spread_s);
        text += ";stamp_bunch_probability=" + exact_number_text(stamp.bunch_probability);
        text += ";stamp_bunch_mean_messages=" + exact_number_text(stamp.bunch_mean_messages);
        text += ";stamp_min_spacing_s=" + exact_number_text(stamp.min_spacing_s);
    }
    // Repeats only with a repeat probability: without one the log is the one without the key.
    if (sensor.repeat_probability != 0.0) {
        text += ";repeat_probability=" + exact_number_text(sensor.repeat_probability);
        text += ";repeat_burst_mean_samples=" + exact_number_text(sensor.repeat_burst_mean_samples);
    }
    // rates_hz is left out: it chooses which cells exist, not what a run measures.
    return text;
}

std::string limits_identity_text(const Matrix& matrix) {
    return "timeout_s=" + exact_number_text(matrix.timeout_s) +
           ";memory_mib=" + exact_number_text(matrix.memory_limit_mib) + ";cpu_time_s=" +
           (matrix.cpu_time_limit_s ? exact_number_text(*matrix.cpu_time_limit_s) : std::string("none"));
}

std::string keep_identity_text(const KeepRule& keep, bool keeps_estimates) {
    if (!keeps_estimates) return "";
    return "window_s=" + exact_number_text(keep.window_begin_s) + "," + exact_number_text(keep.window_end_s);
}

std::string run_id(const RunIdentity& identity) {
    std::string fields;
    auto add = [&fields](const std::string& name, const std::string& value) {
        fields += name + "=" + value + "\n";
    };
    add("estimator", identity.estimator);
    add("plugin_version", identity.plugin_version);
    // Only when known, so that ids computed without a library file (tests) keep their values.
    if (!identity.plugin_sha256.empty()) add("plugin_sha256", identity.plugin_sha256);
    add("params", identity.params);
    add("scenario", identity.scenario);
    add("scenario_hash", identity.scenario_hash);
    add("truth_rate_hz", exact_number_text(identity.truth_rate_hz));
    add("rate_hz", exact_number_text(identity.rate_hz));
    add("sensor", identity.sensor);
    add("seed", std::to_string(identity.seed));
    add("warmup_s", exact_number_text(identity.scoring.warmup_s));
    add("delay_search_min_s", exact_number_text(identity.scoring.delay_search_min_s));
    add("delay_search_max_s", exact_number_text(identity.scoring.delay_search_max_s));
    if (!identity.limits.empty()) add("limits", identity.limits);
    if (!identity.keep.empty()) add("keep", identity.keep);
    return sha256_hex(fields).substr(0, 16);
}

}  // namespace estbench
