// Misbehaves while describing itself: info() throws, so the SDK's entry point returns NULL
// instead of a descriptor. The host must refuse the library with a message, not crash.
#include <estbench/estimator.hpp>

#include <stdexcept>

namespace {

class InfoThrows final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        throw std::runtime_error("info_throws: deliberate failure in info()");
    }
    explicit InfoThrows(const estbench::Setup&) {}
    void update(const estbench::Sample&, estbench::Estimate&) override {}
};

}  // namespace

ESTBENCH_PLUGIN(InfoThrows)
