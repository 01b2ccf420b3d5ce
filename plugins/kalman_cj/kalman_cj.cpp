// The Kalman family's constant-jerk member (4 states: angle, velocity, acceleration, jerk).
// Implementation shared with kalman_cv and kalman: plugins/kalman_common/.
// Docs: docs/estimators/kalman_cj.md.
#include "kalman_common/kalman_filter.hpp"

#include <estbench/estimator.hpp>

namespace {

using namespace estbench;

class ConstantJerkKalmanFilter final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = "kalman_cj";
        info.version = "1.0.0";
        info.description =
            "Constant-jerk Kalman filter per joint (angle, velocity, acceleration, jerk); "
            "reports variances";
        info.is_causal = true;
        info.reports_variance = true;
        info.warmup_samples = 50;
        info.parameters = kalman::family_parameters<4>(
            {"(rad/s^3)^2", "(rad/s^4)^2/Hz", 1.0, 50.0,
             "noise_model 0: Q = diag(0, 0, 0, q) per nominal step T (scaled by dt/T for other "
             "steps)",
             "noise_model 1: white-snap spectral density; q_c = q / T gives the per-step "
             "filter's noise rate", 1e-6, 1e12});
        return info;
    }

    explicit ConstantJerkKalmanFilter(const Setup& setup) : filter_(setup, "kalman_cj") {}

    void update(const Sample& sample, Estimate& estimate) override {
        filter_.update(sample, estimate);
    }

private:
    kalman::FamilyFilter<4> filter_;
};

}  // namespace

ESTBENCH_PLUGIN(ConstantJerkKalmanFilter)
