// Reads a sensor model from YAML with the strict YAML node (yaml/strict_node.hpp). Every key
// is documented in docs/sensors.md; unknown keys, duplicate keys and values of the wrong kind
// are errors "file:line: key: what was expected".
#include "sensor/sensor_model.hpp"
#include "yaml/strict_node.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace estbench {

namespace {

[[noreturn]] void raise_sensor_error(const std::string& message) { throw SensorModelError(message); }

double non_negative(const StrictNode& place, const std::string& unit) {
    const std::optional<double> value = place.number_if_any();
    if (!value || *value < 0.0) place.fail("expected a number >= 0 (" + unit + "), got " + place.describe());
    return *value;
}

double probability(const StrictNode& place) {
    const double value = place.as_number();
    if (!(value >= 0.0 && value < 1.0)) place.fail("expected a probability in [0, 1), got " + place.describe());
    return value;
}

double mean_at_least_one(const StrictNode& place, const std::string& unit) {
    const double value = place.as_number();
    if (!(value >= 1.0)) place.fail("expected a mean >= 1 (" + unit + "), got " + place.describe());
    return value;
}

void read_noise(const StrictNode& noise, SensorModel& sensor) {
    if (noise.is_word("none")) return;
    noise.require_mapping({"kind", "bound_rad", "sigma_rad"});
    const StrictNode kind = noise.child("kind");
    if (!kind.present()) noise.fail("missing key 'kind' (uniform, gaussian or none)");
    const std::string kind_text = kind.as_choice({"uniform", "gaussian", "none"});
    const StrictNode bound = noise.child("bound_rad");
    const StrictNode sigma = noise.child("sigma_rad");
    if (kind_text == "uniform") {
        if (sigma.present()) sigma.fail("sigma_rad is for gaussian noise; uniform noise takes bound_rad");
        if (!bound.present()) noise.fail("missing key 'bound_rad' (uniform noise on [-d, d], rad)");
        sensor.noise = NoiseKind::uniform;
        sensor.noise_bound_rad = non_negative(bound, "rad");
    } else if (kind_text == "gaussian") {
        if (bound.present()) bound.fail("bound_rad is for uniform noise; gaussian noise takes sigma_rad");
        if (!sigma.present()) noise.fail("missing key 'sigma_rad' (standard deviation, rad)");
        sensor.noise = NoiseKind::gaussian;
        sensor.noise_sigma_rad = non_negative(sigma, "rad");
    } else {
        if (bound.present()) bound.fail("noise of kind none takes no bound_rad");
        if (sigma.present()) sigma.fail("noise of kind none takes no sigma_rad");
    }
}

// A number or a non-empty list of numbers, each > 0 (and whole, for counts).
std::vector<double> positive_values(const StrictNode& place, bool whole, const std::string& expected) {
    const auto check = [&](const StrictNode& item) {
        const double v = item.as_number();
        if (!(v > 0.0) || (whole && v != std::floor(v))) item.fail("expected " + expected + ", got " + item.describe());
        return v;
    };
    std::vector<double> values;
    if (place.yaml().IsSequence()) {
        if (place.size() == 0) place.fail("expected " + expected + " or a list of them, got []");
        for (std::size_t i = 0; i < place.size(); ++i) values.push_back(check(place.element(i)));
    } else {
        values.push_back(check(place));
    }
    return values;
}

void read_quantization(const StrictNode& quantization, SensorModel& sensor) {
    sensor.places.quantization = quantization.where();
    if (quantization.is_word("none")) return;
    quantization.require_mapping({"counts_per_turn", "step_rad", "rounding"});
    const StrictNode counts = quantization.child("counts_per_turn");
    const StrictNode step = quantization.child("step_rad");
    if (counts.present() == step.present())
        quantization.fail("expected exactly one of counts_per_turn (encoder counts per joint "
                          "turn) and step_rad (grid step, rad)");
    if (counts.present()) {
        for (double n : positive_values(counts, true, "a whole number of counts > 0"))
            sensor.quantization_step_rad.push_back(2.0 * std::numbers::pi / n);
    } else {
        sensor.quantization_step_rad = positive_values(step, false, "a step > 0 (rad)");
    }
    if (const StrictNode rounding = quantization.child("rounding"); rounding.present())
        sensor.quantization_rounding = rounding.as_choice({"nearest", "truncate"}) == "truncate"
                                           ? QuantizationRounding::truncate
                                           : QuantizationRounding::nearest;
}

// {probability: p, burst_mean_samples: m}: bursts of `what` (burst_process.hpp).
void read_bursts(const StrictNode& bursts, const std::string& what, double& probability_out,
                 double& burst_mean_out) {
    bursts.require_mapping({"probability", "burst_mean_samples"});
    const StrictNode p = bursts.child("probability");
    if (!p.present())
        bursts.fail("missing key 'probability' (chance that a burst of " + what + " starts, [0, 1))");
    probability_out = probability(p);
    if (const StrictNode burst = bursts.child("burst_mean_samples"); burst.present())
        burst_mean_out = mean_at_least_one(burst, "samples");
}

void read_drops(const StrictNode& drops, SensorModel& sensor) {
    read_bursts(drops, "drops", sensor.drop_probability, sensor.drop_burst_mean_samples);
}

void read_repeats(const StrictNode& repeats, SensorModel& sensor) {
    sensor.places.repeats = repeats.where();
    read_bursts(repeats, "repeated readings", sensor.repeat_probability, sensor.repeat_burst_mean_samples);
}

void read_stamp(const StrictNode& stamp, SensorModel& sensor) {
    stamp.require_mapping({"at", "error_s", "delay_s", "delay_spread_s", "bunching"});
    StampModel& model = sensor.stamp;
    if (const StrictNode at = stamp.child("at"); at.present())
        model.at = at.as_choice({"sample", "receipt"}) == "receipt" ? StampSource::receipt : StampSource::sample;
    if (const StrictNode e = stamp.child("error_s"); e.present()) model.error_bound_s = non_negative(e, "s");
    const auto receipt_only = [&](const StrictNode& place) {
        if (model.at != StampSource::receipt)
            place.fail("changes only stamps taken at receipt: add at: receipt (stamps taken at the "
                       "sampling instant carry no transport delay)");
    };
    if (const StrictNode d = stamp.child("delay_s"); d.present()) {
        receipt_only(d);
        model.delay_s = non_negative(d, "s");
    }
    if (const StrictNode d = stamp.child("delay_spread_s"); d.present()) {
        receipt_only(d);
        model.delay_spread_s = non_negative(d, "s");
    }
    if (const StrictNode b = stamp.child("bunching"); b.present()) {
        receipt_only(b);
        b.require_mapping({"probability", "mean_messages"});
        model.bunch_probability = probability(b.required("probability"));
        if (const StrictNode m = b.child("mean_messages"); m.present())
            model.bunch_mean_messages = mean_at_least_one(m, "messages");
    }
}

void read_rates(const StrictNode& rates, SensorModel& sensor) {
    sensor.places.rates = rates.where();
    rates.require_list();
    for (std::size_t i = 0; i < rates.size(); ++i) {
        const StrictNode item = rates.element(i);
        const double rate = item.as_positive_number();
        if (std::find(sensor.rates_hz.begin(), sensor.rates_hz.end(), rate) != sensor.rates_hz.end())
            item.fail("rate listed twice");
        sensor.rates_hz.push_back(rate);
    }
}

int line_of(const YAML::Node& node) {
    if (!node.IsDefined()) return 0;
    const YAML::Mark mark = node.Mark();
    return mark.line < 0 ? 0 : mark.line + 1;
}

}  // namespace

SensorModel parse_sensor_model(const StrictNode& top) {
    top.require_mapping({"name", "noise", "quantization", "drops", "repeats", "timestamp_jitter_s",
                         "jitter_fraction_of_period", "interpolate_truth", "stamp", "rates_hz"});
    SensorModel sensor;
    sensor.places.sensor = top.where();
    sensor.places.jitter = top.where();
    if (const StrictNode name = top.child("name"); name.present()) {
        sensor.name = name.as_text();
        if (sensor.name.empty()) name.fail("expected a non-empty name");
    }
    if (const StrictNode noise = top.child("noise"); noise.present()) read_noise(noise, sensor);
    if (const StrictNode q = top.child("quantization"); q.present()) read_quantization(q, sensor);
    if (const StrictNode drops = top.child("drops"); drops.present()) read_drops(drops, sensor);
    if (const StrictNode repeats = top.child("repeats"); repeats.present()) read_repeats(repeats, sensor);
    top.count_present({"timestamp_jitter_s", "jitter_fraction_of_period"});
    if (const StrictNode jitter = top.child("timestamp_jitter_s"); jitter.present()) {
        sensor.timestamp_jitter_s = non_negative(jitter, "s");
        sensor.places.jitter = jitter.where();
    }
    if (const StrictNode fraction = top.child("jitter_fraction_of_period"); fraction.present()) {
        sensor.jitter_fraction_of_period = fraction.as_number();
        if (!(sensor.jitter_fraction_of_period >= 0.0 && sensor.jitter_fraction_of_period < 0.5))
            fraction.fail("expected a fraction of the sample period in [0, 0.5), got " + fraction.describe());
        sensor.places.jitter = fraction.where();
    }
    if (const StrictNode interpolate = top.child("interpolate_truth"); interpolate.present())
        sensor.interpolate_truth = interpolate.as_bool();
    if (const StrictNode stamp = top.child("stamp"); stamp.present()) read_stamp(stamp, sensor);
    if (const StrictNode rates = top.child("rates_hz"); rates.present()) read_rates(rates, sensor);
    return sensor;
}

SensorModel parse_sensor_model(const YAML::Node& node, const std::string& where) {
    // `where` is "file" or "file: key.path" (the sensor's place in a bigger file).
    const std::size_t split = where.find(": ");
    const std::string file = split == std::string::npos ? where : where.substr(0, split);
    const std::string key = split == std::string::npos ? "" : where.substr(split + 2);
    return parse_sensor_model(StrictNode(file, node, key, line_of(node), raise_sensor_error));
}

}  // namespace estbench
