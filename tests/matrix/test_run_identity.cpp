// Run ids: stable across processes (a golden value), and different when any field differs.
#include "matrix/run_identity.hpp"

#include <gtest/gtest.h>

#include <set>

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

}  // namespace
}  // namespace estbench
