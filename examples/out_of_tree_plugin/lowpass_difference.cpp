// Low-pass filtered differences: the backward difference of the positions, smoothed by a
// first-order low-pass filter of time constant tau; the acceleration is the backward
// difference of that smoothed velocity. With h = t_k - t_{k-1}, the actual step:
//
//   raw velocity   r_k = (y_k - y_{k-1}) / h
//   velocity       v_k = v_{k-1} + alpha (r_k - v_{k-1}),   alpha = h / (tau + h)
//   acceleration   a_k = (v_k - v_{k-1}) / h
//
// alpha comes from the backward-Euler discretisation of tau v' + v = r, so irregular steps and
// gaps (a longer h) are handled by the formula itself. tau = 0 gives plain backward
// differences. The filter starts at the first raw velocity, so a ramp is tracked exactly from
// the second sample on; the smoothing lags a changing velocity by about tau.
#include <estbench/estimator.hpp>

#include <vector>

namespace {

class LowpassDifference final : public estbench::Estimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "lowpass_difference";
        info.version = "1.0.0";
        info.description = "Backward difference velocity through a first-order low-pass filter";
        info.is_causal = true;
        info.reports_variance = false;
        info.warmup_samples = 2;  // velocity from sample 1, acceleration from sample 2
        info.parameters = {
            {"time_constant_s", "s", 0.01, 0.0, 10.0,
             "time constant tau of the low-pass filter on the velocity; 0 disables it"},
        };
        return info;
    }

    explicit LowpassDifference(const estbench::Setup& setup)
        : time_constant_s_(setup.parameter("time_constant_s")),
          previous_q_(setup.joint_count()), previous_v_(setup.joint_count()) {}

    void update(const estbench::Sample& sample, estbench::Estimate& estimate) override {
        const double h = sample.time_s - previous_t_;  // > 0: the host guarantees it
        const double alpha = h / (time_constant_s_ + h);
        for (std::size_t j = 0; j < sample.position_rad.size(); ++j) {
            const double q = sample.position_rad[j];
            double v = 0.0;
            double a = 0.0;
            if (samples_seen_ >= 1) {
                const double raw = (q - previous_q_[j]) / h;
                v = samples_seen_ == 1 ? raw : previous_v_[j] + alpha * (raw - previous_v_[j]);
            }
            if (samples_seen_ >= 2) a = (v - previous_v_[j]) / h;
            estimate.position_rad[j] = q;
            estimate.velocity_rad_s[j] = v;
            estimate.acceleration_rad_s2[j] = a;
            previous_q_[j] = q;
            previous_v_[j] = v;
        }
        previous_t_ = sample.time_s;
        ++samples_seen_;
    }

private:
    double time_constant_s_;          // s
    std::vector<double> previous_q_;  // rad
    std::vector<double> previous_v_;  // rad/s
    double previous_t_ = 0.0;         // s
    std::size_t samples_seen_ = 0;
};

}  // namespace

ESTBENCH_PLUGIN(LowpassDifference)
