// The same truth, sensor, rate and seed give the same bytes; another seed gives other bytes.
#include "sensor/sensor_model.hpp"
#include "sensor/sine_truth.hpp"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <numbers>

namespace estbench {
namespace {

// Every effect at once: noise, per-joint quantization, drops in bursts, jitter.
SensorModel everything() {
    SensorModel sensor;
    sensor.name = "everything";
    sensor.noise = NoiseKind::gaussian;
    sensor.noise_sigma_rad = 0.004;
    for (double counts : {3686400.0, 3686400.0, 3686400.0, 2534400.0, 2534400.0, 2534400.0})
        sensor.quantization_step_rad.push_back(2.0 * std::numbers::pi / counts);
    sensor.drop_probability = 0.02;
    sensor.drop_burst_mean_samples = 3.0;
    sensor.timestamp_jitter_s = 2e-4;
    return sensor;
}

std::uint64_t fnv1a(const std::string& bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ull;
    for (unsigned char c : bytes) hash = (hash ^ c) * 0x100000001b3ull;
    return hash;
}

TEST(MeasureDeterminism, SameSeedSameBytesOtherSeedOtherBytes) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 10000.0, 5.0);
    const SensorModel sensor = everything();
    const std::string first = testing::log_bytes(measure(truth, sensor, 1000.0, 123));
    const std::string again = testing::log_bytes(measure(truth, sensor, 1000.0, 123));
    const std::string other = testing::log_bytes(measure(truth, sensor, 1000.0, 124));
    EXPECT_EQ(first, again);
    EXPECT_NE(first, other);
    // No state is carried from one measurement to the next.
    measure(truth, sensor, 500.0, 9);
    EXPECT_EQ(testing::log_bytes(measure(truth, sensor, 1000.0, 123)), first);
}

TEST(MeasureDeterminism, UniformNoiseSeedsDiffer) {
    const KinematicSeries truth = testing::sine_truth(testing::six_sines(), 1000.0, 2.0);
    SensorModel sensor;
    sensor.noise = NoiseKind::uniform;
    sensor.noise_bound_rad = 0.026;
    const PositionLog a = measure(truth, sensor, 50.0, 1);
    const PositionLog b = measure(truth, sensor, 50.0, 2);
    ASSERT_EQ(a.sample_count(), b.sample_count());
    std::size_t equal = 0;
    for (std::size_t i = 0; i < a.position_rad.data.size(); ++i)
        equal += a.position_rad.data[i] == b.position_rad.data[i];
    EXPECT_EQ(equal, 0u);
}

// Recorded on Debian 12 x86-64 (GCC 12). The sensor uses the standard engine and IEEE basic
// operations only (no FMA contraction), so every conforming platform gives these bytes; update
// the value only when the sensor model is changed on purpose, and say so in docs/sensors.md.
// The truth is a cubic per joint, computed with basic operations only (a sine would depend on
// the platform's libm).
KinematicSeries cubic_truth(double rate_hz, double duration_s) {
    KinematicSeries truth;
    truth.position_rad.joint_count = truth.velocity_rad_s.joint_count =
        truth.acceleration_rad_s2.joint_count = 6;
    const auto reports = static_cast<std::size_t>(duration_s * rate_hz) + 1;
    for (std::size_t i = 0; i < reports; ++i) {
        const double t = static_cast<double>(i) / rate_hz;
        truth.time_s.push_back(t);
        for (int j = 0; j < 6; ++j) {
            const double a = 0.1 * j, b = 0.5 - 0.2 * j, c = 0.03 * (j - 2), d = -0.01 * j;
            truth.position_rad.data.push_back(a + t * (b + t * (c + t * d)));
            truth.velocity_rad_s.data.push_back(b + t * (2.0 * c + t * 3.0 * d));
            truth.acceleration_rad_s2.data.push_back(2.0 * c + t * 6.0 * d);
        }
    }
    return truth;
}

TEST(MeasureDeterminism, GoldenLogIsPortable) {
    const KinematicSeries truth = cubic_truth(10000.0, 5.0);
    const PositionLog log = measure(truth, everything(), 1000.0, 123);
    EXPECT_EQ(fnv1a(testing::log_bytes(log)), 587735031561018555ull);
}

// Repeats on top of every effect: recorded when the key was added (same platform as above).
TEST(MeasureDeterminism, GoldenLogWithRepeatsIsPortable) {
    const KinematicSeries truth = cubic_truth(10000.0, 5.0);
    SensorModel sensor = everything();
    sensor.repeat_probability = 0.06;
    sensor.repeat_burst_mean_samples = 2.0;
    const PositionLog log = measure(truth, sensor, 1000.0, 123);
    EXPECT_EQ(fnv1a(testing::log_bytes(log)), 15655664149600153614ull);
}

// The sensors of the committed matrices and sensor files (none has `repeats`), and one of every
// other effect, as their YAML reads: the hash of the log's bytes (stamps, positions, missed
// counts and, when stamped, the true instants) at three rates. Recorded at commit f972cb2, before
// the `repeats` key existed: a sensor without the key measures the same bytes as then, so the
// published results and their run ids stay as they are.
struct LegacySensor {
    const char* yaml;
    std::uint64_t hash_50_hz, hash_1000_hz, hash_10000_hz;
};

std::uint64_t log_hash(const PositionLog& log) {
    std::string bytes = testing::log_bytes(log);
    bytes.append(reinterpret_cast<const char*>(log.sample_time_s.data()),
                 log.sample_time_s.size() * sizeof(double));
    return fnv1a(bytes);
}

TEST(MeasureDeterminism, SensorsWithoutRepeatsMeasureTheBytesTheyMeasuredBefore) {
    const LegacySensor sensors[] = {
        // default_matrix.yaml: paper_uniform, jaco2_encoder
        {"noise: {kind: uniform, bound_rad: 0.026}",
         15021104695789336615ull, 7973292853095054112ull, 9722661994026380279ull},
        {"quantization: {counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]}",
         17278980813180280133ull, 4166344426361923220ull, 738099508323503639ull},
        // ros_timing_matrix.yaml: ros_stamp_1ms (at 50 and 1000 Hz; 10 kHz is for the hash only)
        {"quantization: {counts_per_turn: [3686400, 3686400, 3686400, 2534400, 2534400, 2534400]}\n"
         "stamp: {at: sample, error_s: 0.001}",
         16698601936698654175ull, 14910666541771537207ull, 965181548604419739ull},
        // paper_ros_receipt
        {"noise: {kind: uniform, bound_rad: 0.026}\njitter_fraction_of_period: 0.05\n"
         "stamp: {at: receipt, delay_s: 0.0005, delay_spread_s: 0.0005,\n"
         "        bunching: {probability: 0.01, mean_messages: 3}}",
         14457405747277453961ull, 4442947396751248897ull, 15144297544707874269ull},
        // drops in bursts, Gaussian noise, truncation, interpolation
        {"noise: {kind: gaussian, sigma_rad: 0.001}\nquantization: {step_rad: 1.0e-4, rounding: truncate}\n"
         "drops: {probability: 0.2, burst_mean_samples: 1.5}\ninterpolate_truth: true",
         6955650930799391260ull, 10514814381366745647ull, 9667410519155135265ull},
        {"drops: {probability: 0.01}\ntimestamp_jitter_s: 2.0e-5",
         16210922434207114086ull, 14695452080683234326ull, 13759179882477057046ull},
    };
    const KinematicSeries truth = cubic_truth(10000.0, 5.0);
    for (const LegacySensor& legacy : sensors) {
        const SensorModel sensor = parse_sensor_model(YAML::Load(legacy.yaml), "legacy.yaml");
        EXPECT_EQ(log_hash(measure(truth, sensor, 50.0, 7)), legacy.hash_50_hz) << legacy.yaml;
        EXPECT_EQ(log_hash(measure(truth, sensor, 1000.0, 7)), legacy.hash_1000_hz) << legacy.yaml;
        EXPECT_EQ(log_hash(measure(truth, sensor, 10000.0, 7)), legacy.hash_10000_hz) << legacy.yaml;
    }
}

}  // namespace
}  // namespace estbench
