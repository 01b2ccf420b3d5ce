// Does not misbehave: a probe that echoes what the host gave it, so tests can check that
// parameters, sensor description, nominal period and gaps reach the plugin unchanged.
//   position              = measured position
//   velocity              = gain * measured position            (gain: a parameter)
//   acceleration          = nominal period (s)
//   position variance     = missed_samples of this sample
//   velocity variance     = noise bound (rad), 0 when unknown
//   acceleration variance = quantization step (rad) + offset (a second parameter), 0 + offset
//                           when the step is unknown
#include <estbench/estimator.hpp>

namespace {

class SetupEcho final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "setup_echo";
        info.version = "1.0.0";
        info.description = "Test plugin: echoes its parameters, sensor and period as estimates";
        info.is_causal = true;
        info.reports_variance = true;
        info.parameters = {
            {"gain", "1/s", 1.0, 0.0, 10.0, "velocity = gain * position"},
            {"offset", "rad", 0.0, -1.0, 1.0, "added to the acceleration variance"},
        };
        return info;
    }

    explicit SetupEcho(const estbench::Setup& setup)
        : gain_(setup.parameter("gain")), offset_(setup.parameter("offset")),
          period_s_(setup.nominal_period_s()),
          noise_bound_rad_(setup.sensor().noise_bound_rad.value_or(0.0)),
          quantization_step_rad_(setup.sensor().quantization_step_rad.value_or(0.0)) {}

    void update(const estbench::Sample& sample, estbench::Estimate& estimate) override {
        for (std::size_t j = 0; j < sample.position_rad.size(); ++j) {
            estimate.position_rad[j] = sample.position_rad[j];
            estimate.velocity_rad_s[j] = gain_ * sample.position_rad[j];
            estimate.acceleration_rad_s2[j] = period_s_;
            estimate.position_variance[j] = sample.missed_samples;
            estimate.velocity_variance[j] = noise_bound_rad_;
            estimate.acceleration_variance[j] = quantization_step_rad_ + offset_;
        }
    }

private:
    double gain_;
    double offset_;
    double period_s_;
    double noise_bound_rad_;
    double quantization_step_rad_;
};

}  // namespace

ESTBENCH_PLUGIN(SetupEcho)
