// Finite differences: the simplest estimator, and the worked example of the plugin SDK.
//
//   velocity      v_k = (y_k - y_{k-1}) / h1                          (backward Euler)
//   acceleration  a_k = 2 ((y_k - y_{k-1})/h1 - (y_{k-1} - y_{k-2})/h2) / (h1 + h2)
//
// with h1 = t_k - t_{k-1} and h2 = t_{k-1} - t_{k-2}, the actual steps. For equal steps T the
// acceleration is the second backward difference (y_k - 2 y_{k-1} + y_{k-2}) / T^2.
// On smooth signals the velocity lags by T/2 and the acceleration by about T. The position
// estimate is the measurement itself. Until two (three) samples exist, velocity (acceleration)
// is 0; the declared warm-up of 2 samples keeps those out of the scores.
#include <estbench/estimator.hpp>

#include <vector>

namespace {

class FiniteDifference final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "finite_difference";
        info.version = "1.0.0";
        info.description = "Backward Euler velocity and second backward difference acceleration";
        info.is_causal = true;
        info.reports_variance = false;
        info.warmup_samples = 2;
        return info;  // no parameters
    }

    explicit FiniteDifference(const estbench::Setup& setup)
        : previous_q_(setup.joint_count()), previous_v_(setup.joint_count()) {}

    void update(const estbench::Sample& sample, estbench::Estimate& estimate) override {
        const double h1 = sample.time_s - previous_t_;
        for (std::size_t j = 0; j < sample.position_rad.size(); ++j) {
            const double q = sample.position_rad[j];
            double v = 0.0;
            double a = 0.0;
            if (samples_seen_ >= 1) v = (q - previous_q_[j]) / h1;
            // (v - previous_v_) / ((h1 + h2) / 2) is the three-point formula above.
            if (samples_seen_ >= 2) a = 2.0 * (v - previous_v_[j]) / (h1 + previous_h_);
            estimate.position_rad[j] = q;
            estimate.velocity_rad_s[j] = v;
            estimate.acceleration_rad_s2[j] = a;
            previous_q_[j] = q;
            previous_v_[j] = v;
        }
        previous_h_ = h1;
        previous_t_ = sample.time_s;
        ++samples_seen_;
    }

private:
    std::vector<double> previous_q_;  // rad
    std::vector<double> previous_v_;  // rad/s
    double previous_t_ = 0.0;         // s
    double previous_h_ = 0.0;         // s, the step before the current one
    std::size_t samples_seen_ = 0;
};

}  // namespace

ESTBENCH_PLUGIN(FiniteDifference)
