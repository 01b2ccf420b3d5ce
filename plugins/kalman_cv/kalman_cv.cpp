// The Kalman family's constant-velocity member (2 states: angle, velocity). Acceleration is
// the difference of successive posterior velocities, with its exact error variance under the
// model. Implementation shared with kalman and kalman_cj: plugins/kalman_common/.
// Docs: docs/estimators/kalman_cv.md.
#include "kalman_common/kalman_filter.hpp"

#include <estbench/estimator.hpp>

namespace {

using namespace estbench;

class ConstantVelocityKalmanFilter final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = "kalman_cv";
        info.version = "1.0.0";
        info.description =
            "Constant-velocity Kalman filter per joint (angle, velocity; acceleration from the "
            "velocity's difference); reports variances";
        info.is_causal = true;
        info.reports_variance = true;
        info.warmup_samples = 50;
        info.parameters = kalman::family_parameters<2>(
            {"(rad/s)^2", "(rad/s^2)^2/Hz", 1e-4, 5e-3,
             "noise_model 0: Q = diag(0, q) per nominal step T (scaled by dt/T for other steps)",
             "noise_model 1: white-acceleration spectral density; q_c = q / T gives the per-step "
             "filter's noise rate", 1e-10, 1e10});
        return info;
    }

    explicit ConstantVelocityKalmanFilter(const Setup& setup) : filter_(setup, "kalman_cv") {}

    void update(const Sample& sample, Estimate& estimate) override {
        filter_.update(sample, estimate);
    }

private:
    kalman::FamilyFilter<2> filter_;
};

}  // namespace

ESTBENCH_PLUGIN(ConstantVelocityKalmanFilter)
