// Reads a sensor model from YAML. Every key is documented in docs/sensors.md; unknown keys,
// duplicate keys and values of the wrong kind are errors that name the file, line and key.
#include "sensor/sensor_model.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <numbers>
#include <set>

namespace estbench {

namespace {

// A node and its place: the caller's `where` plus the key path, and the node's line.
class Place {
public:
    Place(std::string where, std::string key, YAML::Node node)
        : where_(std::move(where)), key_(std::move(key)), node_(std::move(node)) {}

    const YAML::Node& node() const { return node_; }
    const std::string& key() const { return key_; }

    [[noreturn]] void fail(const std::string& what) const {
        std::string text = where_;
        // "file: sensors.s" + ".noise", or "file" + ": noise".
        if (!key_.empty())
            text += (text.empty() ? "" : text.find(": ") == std::string::npos ? ": " : ".") + key_;
        const YAML::Mark mark = node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark();
        if (mark.line >= 0)
            text += " (line " + std::to_string(mark.line + 1) + ", column " +
                    std::to_string(mark.column + 1) + ")";
        throw SensorModelError(text + ": " + what);
    }

    Place child(const std::string& name) const {
        return {where_, key_.empty() ? name : key_ + "." + name, node_[name]};
    }
    Place element(std::size_t index) const {
        return {where_, key_ + "[" + std::to_string(index) + "]", node_[index]};
    }

    std::string text_of_value() const {
        if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
        if (node_.IsSequence()) return "a list";
        if (node_.IsMap()) return "a mapping";
        return "nothing";
    }

    // The node must be a mapping whose keys are all in `allowed`, each once.
    void require_keys(std::initializer_list<const char*> allowed) const {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        if (!node_.IsMap())
            fail("expected a mapping with keys " + list + ", got " + text_of_value());
        std::set<std::string> seen;
        for (const auto& entry : node_) {
            const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "?";
            const Place key_place(where_, key_.empty() ? name : key_ + "." + name, entry.first);
            bool known = false;
            for (const char* a : allowed) known = known || name == a;
            if (!known)
                key_place.fail("unknown key '" + name + "' (expected one of: " + list + ")");
            if (!seen.insert(name).second) key_place.fail("key '" + name + "' given twice");
        }
    }

    bool present() const { return node_.IsDefined() && !node_.IsNull(); }

    double number(const std::string& expected) const {
        double value = 0.0;
        if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, value) ||
            !std::isfinite(value))
            fail("expected " + expected + ", got " + text_of_value());
        return value;
    }

    bool boolean() const {
        bool value = false;
        if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value))
            fail("expected true or false, got " + text_of_value());
        return value;
    }

    std::string text() const {
        if (!node_.IsScalar()) fail("expected a text, got " + text_of_value());
        return node_.Scalar();
    }

    bool is_word(const char* word) const { return node_.IsScalar() && node_.Scalar() == word; }

    // A number or a non-empty list of numbers, each checked by `check` (which may fail()).
    template <class Check>
    std::vector<double> numbers(const std::string& expected, Check check) const {
        std::vector<double> values;
        if (node_.IsSequence()) {
            if (node_.size() == 0) fail("expected " + expected + " or a list of them, got []");
            for (std::size_t i = 0; i < node_.size(); ++i) {
                const Place item = element(i);
                values.push_back(check(item, item.number(expected)));
            }
        } else {
            values.push_back(check(*this, number(expected + " or a list of them")));
        }
        return values;
    }

private:
    std::string where_;
    std::string key_;
    YAML::Node node_;
};

double non_negative(const Place& place, const std::string& unit) {
    const std::string expected = "a number >= 0 (" + unit + ")";
    const double value = place.number(expected);
    if (value < 0.0) place.fail("expected " + expected + ", got " + place.text_of_value());
    return value;
}

void read_noise(const Place& noise, SensorModel& sensor) {
    if (noise.is_word("none")) return;
    noise.require_keys({"kind", "bound_rad", "sigma_rad"});
    const Place kind = noise.child("kind");
    if (!kind.present()) noise.fail("missing key 'kind' (uniform, gaussian or none)");
    const std::string kind_text = kind.text();
    const Place bound = noise.child("bound_rad");
    const Place sigma = noise.child("sigma_rad");
    if (kind_text == "uniform") {
        if (sigma.present())
            sigma.fail("sigma_rad is for gaussian noise; uniform noise takes bound_rad");
        if (!bound.present()) noise.fail("missing key 'bound_rad' (uniform noise on [-d, d], rad)");
        sensor.noise = NoiseKind::uniform;
        sensor.noise_bound_rad = non_negative(bound, "rad");
    } else if (kind_text == "gaussian") {
        if (bound.present())
            bound.fail("bound_rad is for uniform noise; gaussian noise takes sigma_rad");
        if (!sigma.present()) noise.fail("missing key 'sigma_rad' (standard deviation, rad)");
        sensor.noise = NoiseKind::gaussian;
        sensor.noise_sigma_rad = non_negative(sigma, "rad");
    } else if (kind_text == "none") {
        if (bound.present()) bound.fail("noise of kind none takes no bound_rad");
        if (sigma.present()) sigma.fail("noise of kind none takes no sigma_rad");
    } else {
        kind.fail("expected uniform, gaussian or none, got " + kind.text_of_value());
    }
}

void read_quantization(const Place& quantization, SensorModel& sensor) {
    if (quantization.is_word("none")) return;
    quantization.require_keys({"counts_per_turn", "step_rad"});
    const Place counts = quantization.child("counts_per_turn");
    const Place step = quantization.child("step_rad");
    if (counts.present() == step.present())
        quantization.fail(
            "expected exactly one of counts_per_turn (encoder counts per joint "
            "turn) and step_rad (grid step, rad)");
    if (counts.present()) {
        for (double n : counts.numbers("a whole number of counts > 0", [](const Place&p, double v) {
                 if (!(v > 0.0 && v == std::floor(v)))
                     p.fail("expected a whole number of counts > 0, got " + p.text_of_value());
                 return v;
             }))
            sensor.quantization_step_rad.push_back(2.0 * std::numbers::pi / n);
    } else {
        sensor.quantization_step_rad =
            step.numbers("a step > 0 (rad)", [](const Place& p, double v) {
                if (!(v > 0.0)) p.fail("expected a step > 0 (rad), got " + p.text_of_value());
                return v;
            });
    }
}

void read_drops(const Place& drops, SensorModel& sensor) {
    drops.require_keys({"probability", "burst_mean_samples"});
    const Place probability = drops.child("probability");
    if (!probability.present())
        drops.fail("missing key 'probability' (chance that a burst of drops starts, [0, 1))");
    sensor.drop_probability = probability.number("a probability in [0, 1)");
    if (!(sensor.drop_probability >= 0.0 && sensor.drop_probability < 1.0))
        probability.fail("expected a probability in [0, 1), got " + probability.text_of_value());
    const Place burst = drops.child("burst_mean_samples");
    if (burst.present()) {
        sensor.drop_burst_mean_samples = burst.number("a mean burst length >= 1 (samples)");
        if (!(sensor.drop_burst_mean_samples >= 1.0))
            burst.fail("expected a mean burst length >= 1 (samples), got " + burst.text_of_value());
    }
}

}  // namespace

SensorModel parse_sensor_model(const YAML::Node& node, const std::string& where) {
    const Place top(where, "", node);
    top.require_keys(
        {"name", "noise", "quantization", "drops", "timestamp_jitter_s", "interpolate_truth"});
    SensorModel sensor;
    if (const Place name = top.child("name"); name.present()) {
        sensor.name = name.text();
        if (sensor.name.empty()) name.fail("expected a non-empty name");
    }
    if (const Place noise = top.child("noise"); noise.present()) read_noise(noise, sensor);
    if (const Place q = top.child("quantization"); q.present()) read_quantization(q, sensor);
    if (const Place drops = top.child("drops"); drops.present()) read_drops(drops, sensor);
    if (const Place jitter = top.child("timestamp_jitter_s"); jitter.present())
        sensor.timestamp_jitter_s = non_negative(jitter, "s");
    if (const Place interpolate = top.child("interpolate_truth"); interpolate.present())
        sensor.interpolate_truth = interpolate.boolean();
    return sensor;
}

}  // namespace estbench
