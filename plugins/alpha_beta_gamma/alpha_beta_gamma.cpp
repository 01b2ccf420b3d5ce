// Alpha-beta-gamma filter per joint: the triple-integrator predictor with fixed gains, the
// steady state of the kalman plugin's filter (per-step Q = diag(0, 0, q), R) for one tracking
// index Lambda (Kalata 1984). The cheapest model-based estimator: no covariance, three
// multiply-adds per state.
//
//   predict: x- = x + dt v + dt^2/2 a,  v- = v + dt a,  a- = a      dt = t_k - t_{k-1}, actual
//   correct: e = y_k - x-;  x = x- + alpha e,  v = v- + beta e / dt,  a = a- + gamma e / (2 dt^2)
//
// The dimensionless gains (alpha, beta, gamma) are those of the nominal period T; on any other
// step they are applied in that step's own time unit (beta / dt, gamma / (2 dt^2)), so that an
// innovation after a gap corrects the velocity by e / dt-sized amounts, not e / T-sized ones.
// See docs/estimators/alpha_beta_gamma.md.
#include "causal_common/sample_checks.hpp"
#include "steady_state_gains.hpp"

#include <estbench/estimator.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace estbench;

constexpr const char* kId = "alpha_beta_gamma";

// R: the parameter, or from the sensor: the noise's variance (its standard deviation when the
// sensor gives one, ABI 1.1; else d^2/3 for a bound d) plus quantization step^2 / 12.
double measurement_variance(const Setup& setup) {
    const double set = setup.parameter("r");
    if (set > 0.0) return set;
    const SensorInfo& sensor = setup.sensor();
    const double s = sensor.quantization_step_rad.value_or(0.0);
    if (sensor.noise_std_rad) {
        const double r = *sensor.noise_std_rad * *sensor.noise_std_rad + s * s / 12.0;
        if (!(r > 0.0))
            throw std::invalid_argument(
                "alpha_beta_gamma: the sensor declares no noise and no quantization, so R would "
                "be 0; set r=<rad^2> or tracking_index=<value>");
        return r;
    }
    if (!sensor.noise_bound_rad && !sensor.quantization_step_rad)
        throw std::invalid_argument(
            "alpha_beta_gamma: no measurement variance: r = 0 and the sensor declares no noise "
            "bound; set r=<rad^2> or tracking_index=<value>, or give the sensor's noise bound "
            "(--noise-bound)");
    const double d = sensor.noise_bound_rad.value_or(0.0);
    const double r = d * d / 3.0 + s * s / 12.0;
    if (!(r > 0.0))
        throw std::invalid_argument(
            "alpha_beta_gamma: the sensor declares no noise and no quantization, so R would be "
            "0; set r=<rad^2> or tracking_index=<value>");
    return r;
}

// Lambda = sqrt(q) T^2 / sqrt(R), q = q_c T; or the parameter when set.
double tracking_index(const Setup& setup) {
    const double set = setup.parameter("tracking_index");
    if (set > 0.0) return set;
    const double period_s = causal::nominal_period(kId, setup);
    const double q = setup.parameter("q_c") * period_s;
    if (!(q > 0.0))
        throw std::invalid_argument("alpha_beta_gamma: q_c must be positive (or set "
                                    "tracking_index)");
    return std::sqrt(q / measurement_variance(setup)) * period_s * period_s;
}

class AlphaBetaGamma final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.0.0";
        info.description =
            "Alpha-beta-gamma filter: fixed gains of the steady-state triple-integrator Kalman "
            "filter for one tracking index";
        info.is_causal = true;
        info.reports_variance = false;
        info.warmup_samples = 50;
        info.parameters = {
            {"q_c", "(rad/s^3)^2/Hz", 0.5, 0.0, 1e15,
             "jerk noise density: per-step Q = diag(0, 0, q_c T), T the nominal period (0.5 is "
             "the kalman plugin's q = 0.01 at 50 Hz)", Tuning::log(1e-3, 1e4)},
            {"tracking_index", "", 0.0, 0.0, 1e6,
             "Lambda = sqrt(q) T^2 / sqrt(R); 0 = from q_c and R"},
            {"r", "rad^2", 0.0, 0.0, 1e6,
             "measurement variance R; 0 = from the sensor: sigma^2 (or d^2/3) + step^2/12"},
        };
        return info;
    }

    explicit AlphaBetaGamma(const Setup& setup)
        : gains_(alpha_beta_gamma::steady_state_gains(tracking_index(setup))),
          angle_(setup.joint_count()), velocity_(setup.joint_count()),
          acceleration_(setup.joint_count()) {}

    void update(const Sample& sample, Estimate& estimate) override {
        causal::check_sample(kId, sample, started_, previous_time_s_);
        const std::size_t joints = angle_.size();
        if (!started_) {
            for (std::size_t c = 0; c < joints; ++c) {
                angle_[c] = sample.position_rad[c];
                velocity_[c] = 0.0;
                acceleration_[c] = 0.0;
            }
            started_ = true;
        } else {
            const double dt = sample.time_s - previous_time_s_;
            const double half_dt2 = 0.5 * dt * dt;
            const double k0 = gains_.alpha, k1 = gains_.beta / dt, k2 = gains_.gamma / (2.0 * dt * dt);
            for (std::size_t c = 0; c < joints; ++c) {
                const double angle = angle_[c] + dt * velocity_[c] + half_dt2 * acceleration_[c];
                const double velocity = velocity_[c] + dt * acceleration_[c];
                const double innovation = sample.position_rad[c] - angle;
                angle_[c] = angle + k0 * innovation;
                velocity_[c] = velocity + k1 * innovation;
                acceleration_[c] += k2 * innovation;
            }
        }
        previous_time_s_ = sample.time_s;
        for (std::size_t c = 0; c < joints; ++c) {
            estimate.position_rad[c] = angle_[c];
            estimate.velocity_rad_s[c] = velocity_[c];
            estimate.acceleration_rad_s2[c] = acceleration_[c];
        }
    }

private:
    alpha_beta_gamma::Gains gains_;
    std::vector<double> angle_, velocity_, acceleration_;  // rad, rad/s, rad/s^2 per joint
    double previous_time_s_ = 0.0;
    bool started_ = false;
};

}  // namespace

ESTBENCH_PLUGIN(AlphaBetaGamma)
