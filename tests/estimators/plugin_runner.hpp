// Runs a real built estimator plugin, loaded through the host, over hand-made signals.
#pragma once

#include "plugin_host/estimator_instance.hpp"
#include "plugin_host/parameter_values.hpp"
#include "plugin_host/plugin_catalog.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace estbench::test {

// The plugins built by this tree (tests depend on their targets).
inline const PluginCatalog& built_plugins() {
    static const PluginCatalog catalog = PluginCatalog::discover({ESTBENCH_PLUGIN_DIR});
    return catalog;
}

inline std::shared_ptr<const PluginLibrary> built_plugin(const std::string& id) {
    auto plugin = built_plugins().find(id);
    if (!plugin)
        throw std::runtime_error("plugin '" + id + "' not found in " ESTBENCH_PLUGIN_DIR
                                 " (found: " + built_plugins().id_list() + ")");
    return plugin;
}

inline const ParameterInfo* find_parameter(const PluginInfo& info, const std::string& name) {
    for (const ParameterInfo& p : info.parameters)
        if (p.name == name) return &p;
    return nullptr;
}

// One declared parameter as a test expects it.
struct ExpectedParameter {
    const char* name;
    const char* unit;
    double default_value, min_value, max_value;
};

// The plugin declares exactly these parameters, each with its unit, default, range and doc.
inline void expect_declared_parameters(const PluginInfo& info,
                                       const std::vector<ExpectedParameter>& expected) {
    ASSERT_EQ(info.parameters.size(), expected.size());
    for (const ExpectedParameter& e : expected) {
        const ParameterInfo* p = find_parameter(info, e.name);
        ASSERT_NE(p, nullptr) << e.name;
        EXPECT_EQ(p->unit, e.unit) << e.name;
        EXPECT_EQ(p->default_value, e.default_value) << e.name;
        EXPECT_EQ(p->min_value, e.min_value) << e.name;
        EXPECT_EQ(p->max_value, e.max_value) << e.name;
        EXPECT_FALSE(p->documentation.empty()) << e.name;
    }
}

// Samples of one or more joints: time (s), positions per joint (rad), gaps.
struct Signal {
    std::vector<double> time_s;
    std::vector<std::vector<double>> position_rad;  // [joint][sample]
    std::vector<std::uint32_t> missed_samples;      // empty = none

    std::size_t samples() const { return time_s.size(); }
    std::size_t joints() const { return position_rad.size(); }
};

// An estimator's output, [joint][sample]; variances empty unless it reports them.
struct Trace {
    std::vector<std::vector<double>> position, velocity, acceleration;
    std::vector<std::vector<double>> position_variance, velocity_variance,
        acceleration_variance;
};

struct RunOptions {
    std::map<std::string, double> settings;  // NAME=VALUE overrides
    SensorDescription sensor;
    double nominal_period_s = 0.0;  // 0 = the first time step of the signal
};

// Options with the sensor's noise bound (rad) and parameter settings: uniform noise on
// [-bound, bound], so (ABI 1.1) its standard deviation is bound / sqrt(3).
inline RunOptions with_bound(double bound_rad, std::map<std::string, double> settings = {}) {
    RunOptions options;
    options.sensor.noise_bound_rad = bound_rad;
    options.sensor.noise_kind = ESTBENCH_NOISE_UNIFORM;
    options.sensor.noise_std_rad = bound_rad / std::sqrt(3.0);
    options.settings = std::move(settings);
    return options;
}

// Analytic test signals with exact derivatives.
inline double ramp(double t) { return 0.7 + 1.3 * t; }                      // rad; 1.3 rad/s
inline double parabola(double t) { return -0.2 + 0.9 * t - 0.35 * t * t; }  // rad; -0.7 rad/s^2

inline Trace run_plugin(const std::string& id, const Signal& signal, const RunOptions& options) {
    auto plugin = built_plugin(id);
    EstimatorSetup setup;
    setup.joint_count = signal.joints();
    setup.nominal_period_s = options.nominal_period_s > 0.0
                                 ? options.nominal_period_s
                                 : signal.time_s.at(1) - signal.time_s.at(0);
    setup.sensor = options.sensor;
    setup.parameter_values = resolve_parameters(plugin->info(), options.settings);
    EstimatorInstance estimator(plugin, setup);

    const std::size_t joints = signal.joints(), n = signal.samples();
    auto matrix = [&] { return std::vector<std::vector<double>>(joints, std::vector<double>(n)); };
    Trace trace{matrix(), matrix(), matrix(), {}, {}, {}};
    const bool variances = plugin->info().reports_variance;
    if (variances) {
        trace.position_variance = matrix();
        trace.velocity_variance = matrix();
        trace.acceleration_variance = matrix();
    }
    if (plugin->info().is_log_estimator) {  // ABI 1.1: the whole log in one call
        std::vector<double> positions(n * joints);
        for (std::size_t k = 0; k < n; ++k)
            for (std::size_t c = 0; c < joints; ++c)
                positions[k * joints + c] = signal.position_rad[c][k];
        const std::vector<std::uint32_t> missed =
            signal.missed_samples.empty() ? std::vector<std::uint32_t>(n, 0) : signal.missed_samples;
        LogEstimates out = LogEstimates::unwritten(n, joints, variances);
        estimator.estimate_log(signal.time_s, positions, missed, out);
        for (std::size_t k = 0; k < n; ++k)
            for (std::size_t c = 0; c < joints; ++c) {
                const std::size_t at = k * joints + c;
                trace.position[c][k] = out.position_rad[at];
                trace.velocity[c][k] = out.velocity_rad_s[at];
                trace.acceleration[c][k] = out.acceleration_rad_s2[at];
                if (variances) {
                    trace.position_variance[c][k] = out.position_variance[at];
                    trace.velocity_variance[c][k] = out.velocity_variance[at];
                    trace.acceleration_variance[c][k] = out.acceleration_variance[at];
                }
            }
        return trace;
    }
    std::vector<double> row(joints);
    for (std::size_t k = 0; k < n; ++k) {
        for (std::size_t c = 0; c < joints; ++c) row[c] = signal.position_rad[c][k];
        const std::uint32_t missed = signal.missed_samples.empty() ? 0 : signal.missed_samples[k];
        const EstimateView out = estimator.update(signal.time_s[k], row, missed);
        for (std::size_t c = 0; c < joints; ++c) {
            trace.position[c][k] = out.position_rad[c];
            trace.velocity[c][k] = out.velocity_rad_s[c];
            trace.acceleration[c][k] = out.acceleration_rad_s2[c];
            if (variances) {
                trace.position_variance[c][k] = out.position_variance[c];
                trace.velocity_variance[c][k] = out.velocity_variance[c];
                trace.acceleration_variance[c][k] = out.acceleration_variance[c];
            }
        }
    }
    return trace;
}

// Times out of step with whole periods: t_k = t0 + k T, T = 0.0137 s, t0 = 0.3 s.
inline constexpr double kOddPeriod_s = 0.0137;
inline constexpr double kOddStart_s = 0.3;

inline std::vector<double> regular_times(std::size_t n, double period_s = kOddPeriod_s,
                                         double start_s = kOddStart_s) {
    std::vector<double> t(n);
    for (std::size_t k = 0; k < n; ++k) t[k] = start_s + static_cast<double>(k) * period_s;
    return t;
}

// Steps of T (1 + jitter u), u uniform in [-1, 1): irregular but increasing.
inline std::vector<double> jittered_times(std::size_t n, double jitter, std::uint64_t seed,
                                          double period_s = kOddPeriod_s,
                                          double start_s = kOddStart_s) {
    std::mt19937_64 rng(seed);
    std::vector<double> t(n);
    t[0] = start_s;
    for (std::size_t k = 1; k < n; ++k) {
        const double u = 2.0 * (static_cast<double>(rng() >> 11) * 0x1p-53) - 1.0;
        t[k] = t[k - 1] + period_s * (1.0 + jitter * u);
    }
    return t;
}

// One joint sampled from f at the given times.
inline Signal sample_signal(const std::vector<double>& times,
                            const std::function<double(double)>& f) {
    Signal s;
    s.time_s = times;
    s.position_rad.emplace_back();
    for (double t : times) s.position_rad[0].push_back(f(t));
    return s;
}

// Removes the samples at the given indices (ascending) and records the gaps.
inline Signal drop_samples(const Signal& full, const std::vector<std::size_t>& dropped) {
    Signal s;
    s.position_rad.resize(full.joints());
    std::size_t next = 0;
    std::uint32_t missed = 0;
    for (std::size_t k = 0; k < full.samples(); ++k) {
        if (next < dropped.size() && dropped[next] == k) {
            ++next;
            ++missed;
            continue;
        }
        s.time_s.push_back(full.time_s[k]);
        for (std::size_t c = 0; c < full.joints(); ++c)
            s.position_rad[c].push_back(full.position_rad[c][k]);
        s.missed_samples.push_back(missed);
        missed = 0;
    }
    return s;
}

// Uniform noise on [-d, d] from a seeded generator, the same on every platform.
class UniformNoise {
public:
    UniformNoise(double bound, std::uint64_t seed) : bound_(bound), rng_(seed) {}
    double operator()() {
        const double u = static_cast<double>(rng_() >> 11) * 0x1p-53;  // [0, 1)
        return bound_ * (2.0 * u - 1.0);
    }

private:
    double bound_;
    std::mt19937_64 rng_;
};

inline double rms(const std::vector<double>& values) {
    double sum = 0.0;
    for (double v : values) sum += v * v;
    return std::sqrt(sum / static_cast<double>(values.size()));
}

}  // namespace estbench::test
