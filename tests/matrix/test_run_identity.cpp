// Run ids: stable across processes (a golden value), and different when any field differs.
#include "matrix/run_identity.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <utility>
#include <vector>

namespace estbench {
namespace {

RunIdentity base() {
    RunIdentity id;
    id.estimator = "kalman";
    id.plugin_version = "1.0.0";
    id.params = "q=0.01;continuous=0";
    id.scenario = "periodic_toy";
    id.scenario_hash = std::string(64, 'a');
    id.truth_rate_hz = 10000;
    id.rate_hz = 50;
    id.sensor = "name=paper;noise=uniform";
    id.seed = 1;
    return id;
}

TEST(RunIdentity, IsSixteenHexDigitsAndStable) {
    const std::string id = run_id(base());
    ASSERT_EQ(id.size(), 16u);
    EXPECT_EQ(id.find_first_not_of("0123456789abcdef"), std::string::npos);
    EXPECT_EQ(id, run_id(base()));
    // Golden: the first 16 hex digits of `sha256sum` over the lines "estimator=kalman",
    // "plugin_version=1.0.0", ..., "delay_search_max_s=0.5" (computed outside estbench). If it
    // changes, every existing run folder's results stop matching their runs on --resume.
    EXPECT_EQ(id, "7be3f397793a2566");
}

TEST(RunIdentity, EveryFieldChangesTheId) {
    std::set<std::string> ids{run_id(base())};
    auto changed = [&](auto change) {
        RunIdentity id = base();
        change(id);
        return ids.insert(run_id(id)).second;
    };
    EXPECT_TRUE(changed([](RunIdentity& i) { i.estimator = "foaw_endfit"; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.plugin_version = "1.0.1"; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.plugin_sha256 = std::string(64, 'c'); }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.plugin_sha256 = std::string(64, 'd'); }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.params = "q=0.1;continuous=0"; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.scenario = "chirp"; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.scenario_hash = std::string(64, 'b'); }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.truth_rate_hz = 5000; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.rate_hz = 100; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.sensor = "name=encoder"; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.seed = 2; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.scoring.warmup_s = 0.5; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.scoring.delay_search_max_s = 0.2; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.limits = "timeout_s=30;memory_mib=8192;cpu_time_s=none"; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.limits = "timeout_s=10;memory_mib=8192;cpu_time_s=none"; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.keep = "window_s=0,2.5"; }));
    EXPECT_TRUE(changed([](RunIdentity& i) { i.keep = "window_s=0,1"; }));
}

TEST(RunIdentity, LimitsAndKeepWindowTextsHoldEveryValue) {
    Matrix m;
    m.timeout_s = 30;
    m.memory_limit_mib = 512;
    EXPECT_EQ(limits_identity_text(m), "timeout_s=30;memory_mib=512;cpu_time_s=none");
    m.cpu_time_limit_s = 2.5;
    EXPECT_EQ(limits_identity_text(m), "timeout_s=30;memory_mib=512;cpu_time_s=2.5");
    KeepRule keep;
    keep.window_begin_s = 0.25;
    keep.window_end_s = 1;
    EXPECT_EQ(keep_identity_text(keep, true), "window_s=0.25,1");
    EXPECT_EQ(keep_identity_text(keep, false), "");  // a run that keeps nothing: no window in its id
}

TEST(RunIdentity, SensorTextHoldsEveryField) {
    SensorModel s;
    s.name = "enc";
    s.noise = NoiseKind::gaussian;
    s.noise_sigma_rad = 0.001;
    s.quantization_step_rad = {1e-6, 2e-6};
    s.drop_probability = 0.01;
    s.drop_burst_mean_samples = 2;
    s.timestamp_jitter_s = 1e-4;
    s.interpolate_truth = true;
    EXPECT_EQ(sensor_identity_text(s),
              "name=enc;noise=gaussian;noise_bound_rad=0;noise_sigma_rad=0.001;"
              "quantization_step_rad=1e-06,2e-06;drop_probability=0.01;drop_burst_mean_samples=2;"
              "timestamp_jitter_s=1e-04;interpolate_truth=true");
}

// Repeats enter the text, and so the run ids, only with a repeat probability: a sensor without
// one measures the log without the key, whatever its burst mean.
TEST(RunIdentity, SensorTextGainsRepeatsOnlyWithAProbability) {
    SensorModel s;
    s.name = "enc";
    s.quantization_step_rad = {1e-6};
    const std::string without = sensor_identity_text(s);
    EXPECT_EQ(without,
              "name=enc;noise=none;noise_bound_rad=0;noise_sigma_rad=0;quantization_step_rad=1e-06;"
              "drop_probability=0;drop_burst_mean_samples=1;timestamp_jitter_s=0;interpolate_truth=false");
    s.repeat_burst_mean_samples = 3;
    EXPECT_EQ(sensor_identity_text(s), without);
    s.repeat_probability = 0.06;
    EXPECT_EQ(sensor_identity_text(s), without + ";repeat_probability=0.06;repeat_burst_mean_samples=3");
    s.repeat_burst_mean_samples = 1;
    EXPECT_EQ(sensor_identity_text(s), without + ";repeat_probability=0.06;repeat_burst_mean_samples=1");
    // After the stamp settings, which come before it.
    s.stamp.error_bound_s = 1e-3;
    const std::string stamped = sensor_identity_text(s);
    EXPECT_EQ(stamped.substr(stamped.size() - 52), ";repeat_probability=0.06;repeat_burst_mean_samples=1");
    EXPECT_NE(stamped.find(";stamp_error_s=0.001;"), std::string::npos);
}

// The committed matrices' sensors (none has `repeats`) keep the identity texts they had at
// commit f972cb2, before the key existed (recorded there by this loop), so their runs keep
// their ids and the published results stay theirs.
TEST(RunIdentity, CommittedSensorsKeepTheirTexts) {
    const std::string steps =
        "quantization_step_rad=1.7044230976507125e-06,1.7044230976507125e-06,1.7044230976507125e-06,"
        "2.4791608693101273e-06,2.4791608693101273e-06,2.4791608693101273e-06;";
    const std::string defaults = "drop_probability=0;drop_burst_mean_samples=1;timestamp_jitter_s=0;"
                                 "interpolate_truth=false";
    const std::string paper_uniform =
        "name=paper_uniform;noise=uniform;noise_bound_rad=0.026;noise_sigma_rad=0;quantization_step_rad=;" +
        defaults;
    const std::string jaco2_encoder = "name=jaco2_encoder;noise=none;noise_bound_rad=0;noise_sigma_rad=0;" +
                                      steps + defaults;
    const std::string ros_stamp_1ms =
        "name=ros_stamp_1ms;noise=none;noise_bound_rad=0;noise_sigma_rad=0;" + steps + defaults +
        ";stamp_at=sample;stamp_error_s=0.001;stamp_delay_s=0;stamp_delay_spread_s=0;"
        "stamp_bunch_probability=0;stamp_bunch_mean_messages=1;stamp_min_spacing_s=1e-06";
    const std::string paper_ros_receipt =
        "name=paper_ros_receipt;noise=uniform;noise_bound_rad=0.026;noise_sigma_rad=0;quantization_step_rad=;" +
        defaults +
        ";jitter_fraction_of_period=0.05;stamp_at=receipt;stamp_error_s=0;stamp_delay_s=5e-04;"
        "stamp_delay_spread_s=5e-04;stamp_bunch_probability=0.01;stamp_bunch_mean_messages=3;"
        "stamp_min_spacing_s=1e-06";
    const std::pair<const char*, std::vector<std::string>> matrices[] = {
        {"scenarios/default_matrix.yaml", {paper_uniform, jaco2_encoder}},
        {"scenarios/ros_timing_matrix.yaml", {jaco2_encoder, ros_stamp_1ms, paper_uniform, paper_ros_receipt}},
        {"scenarios/speed_matrix.yaml", {paper_uniform, jaco2_encoder}},
    };
    for (const auto& [file, texts] : matrices) {
        const Matrix matrix = load_matrix(std::filesystem::path(ESTBENCH_SOURCE_DIR) / file);
        std::vector<std::string> actual;
        for (const SensorModel& sensor : matrix.sensors) actual.push_back(sensor_identity_text(sensor));
        // The sensors recorded at f972cb2 keep their texts; sensors added since follow them.
        ASSERT_GE(actual.size(), texts.size()) << file;
        actual.resize(texts.size());
        EXPECT_EQ(actual, texts) << file;
    }
}

}  // namespace
}  // namespace estbench
