// Misbehaves in its output: finite estimates for the first 3 samples, then a NaN velocity for
// joint 1 on the fourth (index 3). The runner must record "invalid_output" naming the sample.
#include <estbench/estimator.hpp>

#include <limits>

namespace {

class NanOutput final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "nan_output";
        info.version = "1.0.0";
        info.description = "Test plugin: a NaN velocity on the fourth sample";
        return info;
    }

    explicit NanOutput(const estbench::Setup&) {}

    void update(const estbench::Sample& sample, estbench::Estimate& estimate) override {
        for (std::size_t j = 0; j < sample.position_rad.size(); ++j) {
            estimate.position_rad[j] = sample.position_rad[j];
            estimate.velocity_rad_s[j] = 0.0;
            estimate.acceleration_rad_s2[j] = 0.0;
        }
        if (samples_seen_++ == 3) estimate.velocity_rad_s[0] = std::numeric_limits<double>::quiet_NaN();
    }

private:
    int samples_seen_ = 0;
};

}  // namespace

ESTBENCH_PLUGIN(NanOutput)
