// The position sensor model: turns dense ground truth into what an encoder stream looks like.
// Seeded and deterministic: the same truth, model, rate and seed give the same bytes.
#pragma once

#include "sensor/stamp_model.hpp"
#include "series/kinematic_series.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace YAML { class Node; }

namespace estbench { class StrictNode; }

namespace estbench {

enum class NoiseKind { none, uniform, gaussian };

// How a reading becomes a whole count: to the nearest count, or down to the count below (an
// incremental encoder counts edges it has passed, so its reading is the floor).
enum class QuantizationRounding { nearest, truncate };

// Where a sensor's settings were written ("file:line: sensors.enc.quantization"), so that
// checks made later, against a robot or a rate, can name the place. Empty when not from a file.
struct SensorPlaces {
    std::string sensor;
    std::string quantization;
    std::string jitter;
    std::string rates;
    std::string repeats;
};

struct SensorModel {
    std::string name;                  // as named in the scenario or matrix file
    NoiseKind noise = NoiseKind::none;
    double noise_bound_rad = 0.0;      // uniform: noise on [-d, d]
    double noise_sigma_rad = 0.0;      // gaussian: standard deviation
    // Quantization to an encoder grid: one step per joint (rad), or empty for none.
    // A single value applies to every joint.
    std::vector<double> quantization_step_rad;
    QuantizationRounding quantization_rounding = QuantizationRounding::nearest;
    double drop_probability = 0.0;     // chance that a burst of dropped samples starts at a sample
    double drop_burst_mean_samples = 1.0;  // mean burst length (geometric), >= 1
    // Stale readings (a logger sampling faster than the robot updates its state): a delivered
    // sample repeats the previous delivered sample's positions bit for bit, at its own instant
    // and stamp. At a delivered sample outside a run (never the first), a run of repeats starts
    // with this probability; its length is geometric with mean repeat_burst_mean_samples >= 1.
    // 0: no repeats, no draws (the log is the one without the key).
    double repeat_probability = 0.0;
    double repeat_burst_mean_samples = 1.0;
    double timestamp_jitter_s = 0.0;   // the sample instant is nominal + uniform(-j, j)
    // The same jitter as a fraction of the sample period: j = fraction / rate_hz (a bus whose
    // timing error scales with its cycle). At most one of the two is non-zero.
    double jitter_fraction_of_period = 0.0;
    // The stamps the estimator is given, apart from the sampling instants.
    StampModel stamp;
    // The sampling rates this sensor applies to (Hz); empty: every rate. A matrix skips the
    // other rates for this sensor, with a note.
    std::vector<double> rates_hz;
    SensorPlaces places;  // not part of the sensor's identity
    // Sample between the truth's report times (quintic Hermite interpolation) even without
    // jitter, so that rate_hz need not divide the truth's report rate. Jitter always does.
    bool interpolate_truth = false;

    // What the estimator is told about this sensor (its create args): the noise bound d
    // (uniform: d; gaussian: 3 sigma) and the quantization step (the largest, if per joint).
    std::optional<double> declared_noise_bound_rad() const;
    std::optional<double> declared_quantization_step_rad() const;
    // The sampling-instant jitter bound at a rate (s): timestamp_jitter_s or the fraction.
    double jitter_s_at(double rate_hz) const;
    // Whether the samples fall on the truth's report times (no jitter, no interpolation).
    bool samples_on_report_times() const;
    bool applies_at(double rate_hz) const;
};

class SensorModelError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Reads a sensor model from a YAML mapping; `where` names the file (and key path) for errors,
// e.g. "scenarios/default_matrix.yaml: sensors[1]". Unknown keys are errors.
// Throws SensorModelError with file, line and key.
SensorModel parse_sensor_model(const YAML::Node& node, const std::string& where);
// The same from a strict node (yaml/strict_node.hpp): errors are the node's reader's own
// ("file:line: key: what"), and the sensor keeps its places for later checks.
SensorModel parse_sensor_model(const StrictNode& node);

// Samples `truth` at rate_hz (t = k / rate_hz, k = 0, 1, ...; plus jitter), adds noise,
// quantizes, drops samples, repeats stale readings (in that order; docs/sensors.md says why and
// gives the random-number streams). rate_hz must divide the truth's report rate when there is
// no jitter (then samples fall exactly on report times); with jitter, the truth is interpolated
// with quintic Hermite interpolation on q, qd, qdd. Throws SensorModelError.
PositionLog measure(const KinematicSeries& truth, const SensorModel& sensor, double rate_hz,
                    std::uint64_t seed);

// Checks the model's values (non-negative noise, steps > 0 and one or joint_count of them,
// 0 <= drop and repeat probabilities < 1, burst means >= 1, 0 <= jitter < half the sample
// period, the stamp model's values). joint_count 0 skips the step-count check, rate_hz <= 0 the jitter
// check. Throws SensorModelError naming the setting's place (file:line: key) when known.
void validate_sensor_model(const SensorModel& sensor, std::size_t joint_count, double rate_hz);

// Quantization step of a joint (rad): one value for every joint, or one per joint; 0 for none.
double quantization_step_rad(const SensorModel& sensor, std::size_t joint);

}  // namespace estbench
