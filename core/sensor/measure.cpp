// The sensor model applied to a truth series: sample, add noise, quantize, drop, repeat.
//
// Order, per nominal instant t_k = k / rate_hz:
//   1. sample the truth at the actual instant (t_k + jitter): the reported value itself when the
//      instant is a report time, else the quintic Hermite interpolant;
//   2. add the noise (the analog error of the angle measurement);
//   3. quantize to the encoder grid: an encoder reports whole counts, so every reported value
//      lies on the grid, and the noise before it acts as the dither a real sensor has;
//      (to the nearest count, or truncated down as an incremental encoder counts);
//   4. drop: a lost sample is absent from the log; the next kept sample counts it;
//   5. repeat (a stale reading): a kept sample after the first may carry the previous kept
//      sample's positions instead of its own, bit for bit; its instant and stamp are its own;
//   6. stamp (stamp_model.hpp): the estimator is given the stamps, and the log keeps the true
//      instants for the scoring.
// Random numbers come from independent streams (sensor/portable_random.hpp), one per purpose:
// stream 1 draws one jitter value per nominal instant, stream 2 the drop decisions, stream
// 16 + j one noise value per nominal instant for joint j, streams 3-5 the stamp model's draws
// (one set per nominal instant), stream 6 the repeat decisions (one step per kept sample after
// the first, and only with a repeat probability). Noise and jitter are drawn for dropped and
// repeated instants too, so turning one effect on or off leaves the others' numbers unchanged.
#include "sensor/burst_process.hpp"
#include "sensor/portable_random.hpp"
#include "sensor/sensor_model.hpp"
#include "series/truth_interpolation.hpp"

#include <cmath>
#include <cstdio>
#include <memory>

namespace estbench {

namespace {

constexpr std::uint64_t jitter_stream = 1;
constexpr std::uint64_t drop_stream = 2;
constexpr std::uint64_t repeat_stream = 6;
constexpr std::uint64_t first_noise_stream = 16;

std::string number_text(double value) {
    char text[64];
    std::snprintf(text, sizeof text, "%.12g", value);
    return text;
}

class NoiseSource {
public:
    NoiseSource(const SensorModel& sensor, std::uint64_t seed, std::size_t joint)
        : kind_(sensor.noise),
          scale_(sensor.noise == NoiseKind::uniform ? sensor.noise_bound_rad
                                                    : sensor.noise_sigma_rad),
          random_(seed, first_noise_stream + joint) {}

    double next() {
        switch (kind_) {
            case NoiseKind::uniform: return scale_ * random_.uniform_symmetric();
            case NoiseKind::gaussian: return scale_ * random_.standard_normal();
            case NoiseKind::none: break;
        }
        return 0.0;
    }

private:
    NoiseKind kind_;
    double scale_;
    PortableRandom random_;
};

void check_truth(const KinematicSeries& truth) {
    const std::size_t n = truth.sample_count();
    const std::size_t joints = truth.joint_count();
    if (joints == 0) throw SensorModelError("the truth has no joints");
    if (n < 2)
        throw SensorModelError("the truth has " + std::to_string(n) +
                               " report(s); the sensor needs at least 2");
    if (truth.position_rad.data.size() != n * joints)
        throw SensorModelError("the truth has " + std::to_string(truth.position_rad.data.size()) +
                               " position values for " + std::to_string(n) + " reports x " +
                               std::to_string(joints) + " joints");
    for (std::size_t i = 1; i < n; ++i)
        if (!(truth.time_s[i] > truth.time_s[i - 1]))
            throw SensorModelError(
                "the truth's report times are not strictly increasing at "
                "report " +
                std::to_string(i));
}

}  // namespace

PositionLog measure(const KinematicSeries& truth, const SensorModel& sensor, double rate_hz,
                    std::uint64_t seed) {
    if (!(std::isfinite(rate_hz) && rate_hz > 0.0))
        throw SensorModelError("sampling rate " + number_text(rate_hz) +
                               " Hz: expected a finite rate > 0");
    check_truth(truth);
    const std::size_t joints = truth.joint_count();
    validate_sensor_model(sensor, joints, rate_hz);

    const std::vector<double>& report_times = truth.time_s;
    const double start_s = report_times.front();
    const double end_s = report_times.back();
    const double report_step_s = (end_s - start_s) / static_cast<double>(report_times.size() - 1);
    // Report times are matched within 1e-3 report steps (1e-7 s for a 10 kHz truth): a truth
    // read back from a text file keeps its times to about that.
    const double match_tolerance_s = 1e-3 * report_step_s;
    const double jitter_s = sensor.jitter_s_at(rate_hz);
    const bool interpolate = sensor.interpolate_truth || jitter_s > 0.0;
    const bool truncate = sensor.quantization_rounding == QuantizationRounding::truncate;
    const bool stamped = sensor.stamp.active();
    StampDrawer stamp_drawer(sensor.stamp, seed);
    std::vector<StampDraws> stamp_draws;

    // Nominal instants whose every possible jittered instant lies within the truth (the
    // interpolator accepts times within 1e-6 report steps of its ends).
    const double range_tolerance_s = interpolate ? 1e-7 * report_step_s : match_tolerance_s;
    const double first_s = start_s + jitter_s - range_tolerance_s;
    const double last_s = end_s - jitter_s + range_tolerance_s;
    auto k = static_cast<std::int64_t>(std::ceil(first_s * rate_hz));
    while (static_cast<double>(k) / rate_hz < first_s) ++k;
    while (static_cast<double>(k - 1) / rate_hz >= first_s) --k;
    if (static_cast<double>(k) / rate_hz > last_s)
        throw SensorModelError("no sample instant at " + number_text(rate_hz) +
                               " Hz falls within the truth's times [" + number_text(start_s) +
                               ", " + number_text(end_s) + "] s");

    std::unique_ptr<TruthInterpolator> interpolator;
    if (interpolate) interpolator = std::make_unique<TruthInterpolator>(truth);

    PortableRandom jitter_random(seed, jitter_stream);
    // Lost samples: at an instant outside a burst a burst starts with probability p, geometric
    // length with mean m (burst_process.hpp), one step per nominal instant.
    BurstProcess drops(sensor.drop_probability, sensor.drop_burst_mean_samples, seed, drop_stream);
    // Stale readings: the same process over the kept samples after the first, from its own
    // stream; without a repeat probability it is never stepped and draws nothing.
    const bool repeating = sensor.repeat_probability > 0.0;
    BurstProcess repeats(sensor.repeat_probability, sensor.repeat_burst_mean_samples, seed, repeat_stream);
    std::vector<NoiseSource> noise;
    for (std::size_t j = 0; j < joints; ++j) noise.emplace_back(sensor, seed, j);
    std::vector<double> steps(joints);
    for (std::size_t j = 0; j < joints; ++j) steps[j] = quantization_step_rad(sensor, j);

    PositionLog log;
    log.joint_names = truth.joint_names;
    if (log.joint_names.size() != joints) {
        // q1..qN (default_joint_names' spelling, built here: GCC 12 warns falsely on its
        // "q" + std::to_string when inlined with -Wall).
        log.joint_names.assign(joints, "q");
        for (std::size_t j = 0; j < joints; ++j) log.joint_names[j].append(std::to_string(j + 1));
    }
    log.position_rad.joint_count = joints;
    const auto expected = static_cast<std::size_t>((end_s - start_s) * rate_hz) + 2;
    log.time_s.reserve(expected);
    log.missed_samples.reserve(expected);
    log.position_rad.data.reserve(expected * joints);

    std::vector<double> q(joints), qd(joints), qdd(joints);
    std::size_t report = 0;  // exact sampling: the report at or just before the instant
    std::uint32_t missed = 0;
    for (;; ++k) {
        const double nominal_s = static_cast<double>(k) / rate_hz;
        if (nominal_s > last_s) break;
        double instant_s = nominal_s;
        if (jitter_s > 0.0) instant_s = nominal_s + jitter_s * jitter_random.uniform_symmetric();

        if (interpolate) {
            interpolator->sample(instant_s, q.data(), qd.data(), qdd.data());
        } else {
            while (report + 1 < report_times.size() &&
                   report_times[report + 1] <= nominal_s + match_tolerance_s)
                ++report;
            if (!(std::abs(report_times[report] - nominal_s) <= match_tolerance_s))
                throw SensorModelError(
                    "sensor '" + sensor.name + "': sample instant " + number_text(nominal_s) +
                    " s at " + number_text(rate_hz) + " Hz is not a truth report time (nearest " +
                    number_text(report_times[report]) + " s; the truth is reported every " +
                    number_text(report_step_s) +
                    " s): the rate must divide the truth's report "
                    "rate, or set interpolate_truth: true");
            instant_s = report_times[report];
            const double* row = truth.position_rad.row_data(report);
            q.assign(row, row + joints);
        }

        for (std::size_t j = 0; j < joints; ++j) {
            double value = q[j] + noise[j].next();
            if (steps[j] > 0.0)
                value = steps[j] * (truncate ? std::floor(value / steps[j]) : std::round(value / steps[j]));
            q[j] = value;
        }

        const StampDraws draws = stamped ? stamp_drawer.next() : StampDraws{};
        if (drops.next()) {
            ++missed;
            continue;
        }
        // A stale reading repeats what the logger last delivered (after noise and quantization),
        // bit for bit; the instant, and so the truth it is scored against, stays its own.
        if (repeating && !log.time_s.empty() && repeats.next()) {
            const double* previous = log.position_rad.row_data(log.sample_count() - 1);
            q.assign(previous, previous + joints);
        }
        // Jitter below half the period keeps instants increasing; rounding could only tie them.
        if (!log.time_s.empty() && !(instant_s > log.time_s.back()))
            instant_s = std::nextafter(log.time_s.back(), end_s + 1.0);
        log.time_s.push_back(instant_s);
        log.position_rad.append(q.data());
        log.missed_samples.push_back(missed);
        if (stamped) stamp_draws.push_back(draws);
        missed = 0;
    }
    if (log.time_s.empty())
        throw SensorModelError("sensor '" + sensor.name + "' dropped every sample at " +
                               number_text(rate_hz) + " Hz");
    if (stamped) {
        log.sample_time_s = log.time_s;
        log.time_s = stamp_times(sensor.stamp, log.sample_time_s, stamp_draws);
    }
    return log;
}

}  // namespace estbench
