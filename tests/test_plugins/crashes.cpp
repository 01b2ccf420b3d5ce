// Misbehaves in update(): answers (q, 0, 0) for the first 5 samples, then crashes the
// process on the sixth: a null-pointer write (SIGSEGV) by default, or std::abort()
// (SIGABRT) when its parameter `abort` is 1. The runner must record "crashed" with the signal.
#include <estbench/estimator.hpp>

#include <cstdlib>

namespace {

class Crashes final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "crashes";
        info.version = "1.0.0";
        info.description = "Test plugin: crashes (SIGSEGV, or SIGABRT) on the sixth sample";
        info.parameters = {{"abort", "", 0.0, 0.0, 1.0, "1: std::abort() instead of a segfault"}};
        return info;
    }

    explicit Crashes(const estbench::Setup& setup) : abort_(setup.parameter("abort") != 0.0) {}

    void update(const estbench::Sample& sample, estbench::Estimate& estimate) override {
        if (++samples_seen_ == 6) {
            if (abort_) std::abort();
            volatile int* nowhere = nullptr;
            *nowhere = 1;  // SIGSEGV
        }
        for (std::size_t j = 0; j < sample.position_rad.size(); ++j) {
            estimate.position_rad[j] = sample.position_rad[j];
            estimate.velocity_rad_s[j] = 0.0;
            estimate.acceleration_rad_s2[j] = 0.0;
        }
    }

private:
    bool abort_;
    int samples_seen_ = 0;
};

}  // namespace

ESTBENCH_PLUGIN(Crashes)
