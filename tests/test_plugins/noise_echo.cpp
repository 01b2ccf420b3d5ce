// Does not misbehave: an ABI 1.1 probe that echoes the 1.1 sensor fields and declares the 1.1
// descriptor fields, so tests can check that both cross the boundary unchanged.
//   position     = measured position
//   velocity     = noise kind (0 unknown, 1 none, 2 uniform, 3 gaussian)
//   acceleration = noise standard deviation (rad), -1 when unknown
// Declares warmup_s = 0.25 s and a tuning range per parameter.
#include <estbench/estimator.hpp>

namespace {

class NoiseEcho final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "noise_echo";
        info.version = "1.1.0";
        info.description = "Test plugin: echoes the sensor's noise kind and standard deviation";
        info.warmup_samples = 1;
        info.warmup_s = 0.25;
        info.parameters = {
            {"q", "(rad/s^2)^2", 1.0, 0.0, 1e6, "searched on a log scale",
             estbench::Tuning::log(1e-3, 1e3)},
            {"window", "samples", 4.0, 1.0, 64.0, "searched on integers",
             estbench::Tuning::integer(2.0, 32.0)},
            {"gain", "", 0.5, 0.0, 1.0, "searched linearly", estbench::Tuning::linear(0.1, 0.9)},
            {"fixed", "", 0.0, -1.0, 1.0, "not tuned"},
        };
        return info;
    }

    explicit NoiseEcho(const estbench::Setup& setup)
        : kind_(static_cast<double>(setup.sensor().noise_kind)),
          std_rad_(setup.sensor().noise_std_rad.value_or(-1.0)) {}

    void update(const estbench::Sample& sample, estbench::Estimate& estimate) override {
        for (std::size_t j = 0; j < sample.position_rad.size(); ++j) {
            estimate.position_rad[j] = sample.position_rad[j];
            estimate.velocity_rad_s[j] = kind_;
            estimate.acceleration_rad_s2[j] = std_rad_;
        }
    }

private:
    double kind_;
    double std_rad_;
};

}  // namespace

ESTBENCH_PLUGIN(NoiseEcho)
