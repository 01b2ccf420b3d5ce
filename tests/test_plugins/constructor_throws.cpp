// Misbehaves in its constructor: it loads and describes itself correctly, but every attempt to
// create an estimator throws. The SDK must turn that into an error status with the message,
// and the host into a PluginError, never an exception unwinding through the C boundary.
#include <estbench/estimator.hpp>

#include <stdexcept>

namespace {

class ConstructorThrows final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "constructor_throws";
        info.version = "1.0.0";
        info.description = "Test plugin: its constructor always throws";
        return info;
    }

    explicit ConstructorThrows(const estbench::Setup&) {
        throw std::runtime_error("constructor_throws: deliberate failure in the constructor");
    }

    void update(const estbench::Sample&, estbench::Estimate&) override {}
};

}  // namespace

ESTBENCH_PLUGIN(ConstructorThrows)
