// Second-order Butterworth low-pass on each joint's position, then backward differences of the
// filtered position for velocity and acceleration: the classic industrial estimator.
//
// The filter is the analog Butterworth prototype H(s) = w^2 / (s^2 + sqrt(2) w s + w^2), its
// cutoff pre-warped for the nominal period T, w = (2 / T) tan(pi f_c T), in state-space form
// (filtered position p and its rate), discretized by the bilinear (Tustin) rule over the actual
// step dt:
//   (I - A dt/2) x_k = (I + A dt/2) x_{k-1} + B dt/2 (y_{k-1} + y_k),  p_k = x_k[0]
// At dt = T this is exactly the textbook bilinear biquad with pre-warping (the same transfer
// function); on an irregular step or a gap it is the same analog filter driven by the input
// interpolated linearly between the two samples.
//   v_k = (p_k - p_{k-1}) / h1,  a_k = 2 (v_k - v_{k-1}) / (h1 + h2),  h1, h2 the last two steps
// See docs/estimators/butterworth_difference.md.
#include "causal_common/sample_checks.hpp"

#include <estbench/estimator.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace estbench;

constexpr const char* kId = "butterworth_difference";

// The Tustin step of the 2x2 state-space filter over one dt: x_k = D x_{k-1} + E (y_{k-1} + y_k).
struct TustinStep {
    double d00, d01, d10, d11;  // D = (I - A dt/2)^-1 (I + A dt/2)
    double e0, e1;              // E = (I - A dt/2)^-1 B dt/2

    TustinStep(double omega, double dt) {
        // A = [[0, 1], [-w^2, -sqrt(2) w]], B = [0, w^2].
        const double h = 0.5 * dt, w2 = omega * omega, c = std::numbers::sqrt2 * omega;
        // M = I - A h = [[1, -h], [w^2 h, 1 + c h]];  N = I + A h = [[1, h], [-w^2 h, 1 - c h]].
        const double det = (1.0 + c * h) + w2 * h * h;
        const double m00 = (1.0 + c * h) / det, m01 = h / det, m10 = -w2 * h / det, m11 = 1.0 / det;
        d00 = m00 * 1.0 + m01 * (-w2 * h);
        d01 = m00 * h + m01 * (1.0 - c * h);
        d10 = m10 * 1.0 + m11 * (-w2 * h);
        d11 = m10 * h + m11 * (1.0 - c * h);
        e0 = m01 * w2 * h;
        e1 = m11 * w2 * h;
    }
};

double prewarped_cutoff(const Setup& setup) {
    const double period_s = causal::nominal_period(kId, setup);
    const double cutoff_hz = setup.parameter("cutoff_hz");
    if (!(cutoff_hz * period_s < 0.5))
        throw std::invalid_argument(
            "butterworth_difference: cutoff_hz = " + causal::number(cutoff_hz) +
            " Hz is not below the Nyquist frequency of the nominal rate (" +
            causal::number(0.5 / period_s) + " Hz)");
    return 2.0 / period_s * std::tan(std::numbers::pi * cutoff_hz * period_s);
}

class ButterworthDifference final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.0.0";
        info.description =
            "Second-order Butterworth low-pass on positions (bilinear, pre-warped), then "
            "backward differences for velocity and acceleration";
        info.is_causal = true;
        info.reports_variance = false;
        info.warmup_samples = 3;
        info.parameters = {
            {"cutoff_hz", "Hz", 3.0, 1e-6, 1e9,
             "cutoff (-3 dB) frequency of the Butterworth low-pass; below half the nominal rate",
             Tuning::log(0.2, 20.0)},
        };
        return info;
    }

    explicit ButterworthDifference(const Setup& setup)
        : omega_(prewarped_cutoff(setup)), step_(omega_, setup.nominal_period_s()),
          step_s_(setup.nominal_period_s()), state_(2 * setup.joint_count()),
          input_(setup.joint_count()), filtered_(setup.joint_count()),
          velocity_(setup.joint_count()) {}

    void update(const Sample& sample, Estimate& estimate) override {
        causal::check_sample(kId, sample, samples_ > 0, previous_time_s_);
        const std::size_t joints = input_.size();
        if (samples_ == 0) {
            // At rest on the first reading: no start-up transient on a constant signal.
            for (std::size_t c = 0; c < joints; ++c) {
                state_[2 * c] = sample.position_rad[c];
                state_[2 * c + 1] = 0.0;
                filtered_[c] = input_[c] = sample.position_rad[c];
                velocity_[c] = 0.0;
                estimate.position_rad[c] = filtered_[c];
                estimate.velocity_rad_s[c] = 0.0;
                estimate.acceleration_rad_s2[c] = 0.0;
            }
        } else {
            const double dt = sample.time_s - previous_time_s_;
            if (dt != step_s_) {  // irregular steps rebuild the Tustin step; regular ones reuse it
                step_ = TustinStep(omega_, dt);
                step_s_ = dt;
            }
            const double acceleration_span_s = dt + previous_step_s_;
            for (std::size_t c = 0; c < joints; ++c) {
                const double y = sample.position_rad[c], drive = input_[c] + y;
                const double p = state_[2 * c], rate = state_[2 * c + 1];
                state_[2 * c] = step_.d00 * p + step_.d01 * rate + step_.e0 * drive;
                state_[2 * c + 1] = step_.d10 * p + step_.d11 * rate + step_.e1 * drive;
                input_[c] = y;
                const double velocity = (state_[2 * c] - filtered_[c]) / dt;
                estimate.acceleration_rad_s2[c] =
                    samples_ >= 2 ? 2.0 * (velocity - velocity_[c]) / acceleration_span_s : 0.0;
                filtered_[c] = state_[2 * c];
                velocity_[c] = velocity;
                estimate.position_rad[c] = filtered_[c];
                estimate.velocity_rad_s[c] = velocity;
            }
            previous_step_s_ = dt;
        }
        previous_time_s_ = sample.time_s;
        ++samples_;
    }

private:
    double omega_;  // rad/s, the pre-warped analog cutoff
    TustinStep step_;
    double step_s_;  // the dt that step_ was built for
    std::vector<double> state_;      // [2 joint]: filtered position (rad), its rate (rad/s)
    std::vector<double> input_;      // the previous measurement (rad)
    std::vector<double> filtered_;   // the previous filtered position (rad)
    std::vector<double> velocity_;   // the previous velocity estimate (rad/s)
    double previous_time_s_ = 0.0, previous_step_s_ = 0.0;
    std::size_t samples_ = 0;
};

}  // namespace

ESTBENCH_PLUGIN(ButterworthDifference)
