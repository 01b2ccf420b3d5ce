// The Kalman family's constant-acceleration member (3 states: angle, velocity, acceleration):
// the seed paper's triple-integrator filter, section III, with its id, parameters and defaults
// unchanged since estbench 1.0. The implementation is shared with kalman_cv (2 states) and
// kalman_cj (4 states): plugins/kalman_common/. Docs: docs/estimators.md#kalman.
#include "kalman_common/kalman_filter.hpp"

#include <estbench/estimator.hpp>

namespace {

using namespace estbench;

class KalmanFilter final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = "kalman";
        info.version = "1.1.0";
        info.description =
            "Triple-integrator (constant-acceleration) Kalman filter per joint (angle, velocity, "
            "acceleration); reports variances";
        info.is_causal = true;
        info.reports_variance = true;
        info.warmup_samples = 50;  // the gain is within 1 % of steady state after 40 at 50 Hz
        info.parameters = kalman::family_parameters<3>(
            {"(rad/s^2)^2", "(rad/s^3)^2/Hz", 0.01, 0.5,
             "noise_model 0: Q = diag(0, 0, q) per nominal step T (scaled by dt/T for other "
             "steps)",
             "noise_model 1: white-jerk spectral density; 0.5 gives the same filter as q = 0.01 "
             "at 50 Hz", 1e-8, 1e8});
        return info;
    }

    explicit KalmanFilter(const Setup& setup) : filter_(setup, "kalman") {}

    void update(const Sample& sample, Estimate& estimate) override {
        filter_.update(sample, estimate);
    }

private:
    kalman::FamilyFilter<3> filter_;
};

}  // namespace

ESTBENCH_PLUGIN(KalmanFilter)
