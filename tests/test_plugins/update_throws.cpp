// Misbehaves in update(): it answers the first two samples with (q, 0, 0), then throws on the
// third (index 2). The host must report the plugin's message and the time of the failing
// sample, and keep the two estimates made before it.
#include <estbench/estimator.hpp>

#include <stdexcept>

namespace {

class UpdateThrows final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "update_throws";
        info.version = "1.0.0";
        info.description = "Test plugin: update() throws on the third sample";
        return info;
    }

    explicit UpdateThrows(const estbench::Setup&) {}

    void update(const estbench::Sample& sample, estbench::Estimate& estimate) override {
        if (samples_seen_++ == 2)
            throw std::runtime_error("update_throws: deliberate failure on the third sample");
        for (std::size_t j = 0; j < sample.position_rad.size(); ++j) {
            estimate.position_rad[j] = sample.position_rad[j];
            estimate.velocity_rad_s[j] = 0.0;
            estimate.acceleration_rad_s2[j] = 0.0;
        }
    }

private:
    int samples_seen_ = 0;
};

}  // namespace

ESTBENCH_PLUGIN(UpdateThrows)
