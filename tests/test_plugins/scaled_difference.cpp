// Well-behaved, for the tuning tests: velocity = gain x the backward finite difference, with
// gain declared tunable (ABI 1.1, linear on [0, 4]) and a default of 3 that is far from the
// best gain (about 1 on a noise-free log). `estbench tune` must find the planted optimum from
// the declaration alone, without a range in the matrix.
#include <estbench/estimator.hpp>

#include <vector>

namespace {

class ScaledDifference final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "scaled_difference";
        info.version = "1.0.0";
        info.description = "Test plugin: gain x backward difference, gain tunable";
        info.warmup_samples = 1;
        estbench::Parameter gain{"gain", "", 3.0, 0.0, 10.0, "factor on the backward difference"};
        gain.tuning = estbench::Tuning::linear(0.0, 4.0);
        info.parameters = {gain};
        return info;
    }

    explicit ScaledDifference(const estbench::Setup& setup)
        : gain_(setup.parameter("gain")), previous_(setup.joint_count(), 0.0) {}

    void update(const estbench::Sample& sample, estbench::Estimate& estimate) override {
        for (std::size_t j = 0; j < sample.position_rad.size(); ++j) {
            const double q = sample.position_rad[j];
            estimate.position_rad[j] = q;
            estimate.velocity_rad_s[j] = seen_ ? gain_ * (q - previous_[j]) / (sample.time_s - previous_time_s_) : 0.0;
            estimate.acceleration_rad_s2[j] = 0.0;
            previous_[j] = q;
        }
        previous_time_s_ = sample.time_s;
        seen_ = true;
    }

private:
    double gain_;
    std::vector<double> previous_;
    double previous_time_s_ = 0.0;
    bool seen_ = false;
};

}  // namespace

ESTBENCH_PLUGIN(ScaledDifference)
