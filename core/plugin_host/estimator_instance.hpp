// A live estimator created from a loaded plugin. It holds its library, so the code it runs
// stays loaded for as long as the instance lives.
#pragma once

#include "plugin_host/plugin_library.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

// An error reported by a plugin (its create or update failed); what() carries its message.
class PluginError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct SensorDescription {
    std::optional<double> noise_bound_rad;
    std::optional<double> quantization_step_rad;
    estbench_noise_kind noise_kind = ESTBENCH_NOISE_UNKNOWN;  // ABI 1.1
    std::optional<double> noise_std_rad{};  // ABI 1.1: std of the noise alone, rad
};

struct EstimatorSetup {
    std::size_t joint_count = 0;
    double nominal_period_s = 0.0;
    SensorDescription sensor;
    std::vector<double> parameter_values;  // in the plugin's declared order (resolve_parameters)
};

// The estimate for one sample; spans point into the instance's own buffers and stay valid
// until the next update. Variance spans are empty unless the plugin reports variances.
struct EstimateView {
    std::span<const double> position_rad;
    std::span<const double> velocity_rad_s;
    std::span<const double> acceleration_rad_s2;
    std::span<const double> position_variance;
    std::span<const double> velocity_variance;
    std::span<const double> acceleration_variance;
};

// A whole log's estimates from a log estimator (ABI 1.1), sample-major like the log: joint j of
// sample i at [i * joint_count + j]. Variance vectors are empty unless the plugin reports them.
struct LogEstimates {
    std::vector<double> position_rad, velocity_rad_s, acceleration_rad_s2;
    std::vector<double> position_variance, velocity_variance, acceleration_variance;

    // Buffers for sample_count samples, every element NaN: what a plugin leaves unwritten is
    // then invalid output, never a stale or zero value.
    static LogEstimates unwritten(std::size_t sample_count, std::size_t joint_count,
                                  bool variances);
};

class EstimatorInstance {
public:
    // Throws PluginError when the plugin's create fails.
    EstimatorInstance(std::shared_ptr<const PluginLibrary> library, const EstimatorSetup& setup);
    ~EstimatorInstance();
    EstimatorInstance(const EstimatorInstance&) = delete;
    EstimatorInstance& operator=(const EstimatorInstance&) = delete;

    // Feeds one sample. Throws PluginError when the plugin's update fails, or when it is a log
    // estimator (info().is_log_estimator), which takes the whole log instead.
    EstimateView update(double time_s, std::span<const double> position_rad,
                        std::uint32_t missed_samples = 0);

    // A log estimator's one call (ABI 1.1): the whole log, positions sample-major, one missed
    // count per sample; writes into `out`, made by LogEstimates::unwritten for this log (only
    // the plugin's call happens here, so callers can time it). Throws PluginError when the
    // plugin fails or is not a log estimator; std::invalid_argument for mismatched sizes.
    void estimate_log(std::span<const double> time_s, std::span<const double> position_rad,
                      std::span<const std::uint32_t> missed_samples, LogEstimates& out);

    const PluginInfo& info() const { return library_->info(); }
    std::size_t joint_count() const { return joint_count_; }

private:
    std::shared_ptr<const PluginLibrary> library_;
    void* handle_ = nullptr;
    std::size_t joint_count_ = 0;
    // Six blocks of joint_count doubles: q, qd, qdd, then their variances.
    std::vector<double> buffers_;
    std::vector<char> error_;
    // Fixed for the instance's life, so update() does not rebuild them: the blocks as the
    // plugin is handed them (copied per call: the ABI lets the plugin write the struct) and
    // as the caller reads them.
    estbench_estimate blocks_{};
    EstimateView view_{};
};

}  // namespace estbench
