// Misbehaves in update(): answers the first 10 samples, then never returns from the eleventh
// (a busy loop the compiler may not remove). The runner must kill it at the matrix's time
// limit and record "timeout".
#include <estbench/estimator.hpp>

#include <atomic>

namespace {

class Hangs final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "hangs";
        info.version = "1.0.0";
        info.description = "Test plugin: update() loops forever on the eleventh sample";
        return info;
    }

    explicit Hangs(const estbench::Setup&) {}

    void update(const estbench::Sample& sample, estbench::Estimate& estimate) override {
        if (++samples_seen_ == 11) {
            std::atomic<bool> forever{true};
            while (forever.load(std::memory_order_relaxed)) {
            }
        }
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

ESTBENCH_PLUGIN(Hangs)
