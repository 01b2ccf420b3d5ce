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
    std::optional<double> noise_std_rad;  // ABI 1.1: std of the noise alone, rad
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

class EstimatorInstance {
public:
    // Throws PluginError when the plugin's create fails.
    EstimatorInstance(std::shared_ptr<const PluginLibrary> library, const EstimatorSetup& setup);
    ~EstimatorInstance();
    EstimatorInstance(const EstimatorInstance&) = delete;
    EstimatorInstance& operator=(const EstimatorInstance&) = delete;

    // Feeds one sample. Throws PluginError when the plugin's update fails.
    EstimateView update(double time_s, std::span<const double> position_rad,
                        std::uint32_t missed_samples = 0);

    const PluginInfo& info() const { return library_->info(); }
    std::size_t joint_count() const { return joint_count_; }

private:
    std::shared_ptr<const PluginLibrary> library_;
    void* handle_ = nullptr;
    std::size_t joint_count_ = 0;
    // Six blocks of joint_count doubles: q, qd, qdd, then their variances.
    std::vector<double> buffers_;
    std::vector<char> error_;
};

}  // namespace estbench
