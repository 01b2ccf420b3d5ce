// FROZEN: the 3-state `kalman` plugin exactly as estbench 1.0 shipped it (commit 604706a),
// renamed kalman_1_0 and built into its own folder, so that test_kalman.cpp can show the
// refactored family member reproduces it bit for bit. Do not edit.
// Triple-integrator Kalman filter per joint (seed paper, section III).
//
//   x = (angle, velocity, acceleration), x_k = F(dt) x_{k-1} + w,  y_k = x_k[0] + e
//   F(dt) = [[1, dt, dt^2/2], [0, 1, dt], [0, 0, 1]] with dt the actual step t_k - t_{k-1}
//   Q: noise_model 0 = diag(0, 0, q dt/T) (the paper's per-step Q at dt = T);
//      noise_model 1 = continuous white jerk, q_c [[dt^5/20, dt^4/8, dt^3/6], ...]
//   R = r, or from the sensor: d^2/3 (uniform on [-d, d]) + s^2/12 (quantization step s)
//
// Start: the first measurement is the position, velocity and acceleration are 0, and
// P0 = diag(R, initial_velocity_std^2, initial_acceleration_std^2). Reported variances are the
// diagonal of the posterior P. A gap needs nothing special: dt already spans it.
// All joints share dt, R and P0, hence P and K: the covariance step runs once per sample
// and each joint costs one state predict-and-correct.
#include "triple_integrator.hpp"

#include <estbench/estimator.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace estbench;

constexpr const char* kId = "kalman_1_0";

std::string number(double value) {
    std::ostringstream text;
    text.precision(17);
    text << value;
    return text.str();
}

// R: the parameter, or the sensor's noise bound and quantization step. Throws if neither.
double measurement_variance(const Setup& setup) {
    const double set = setup.parameter("r");
    if (set > 0.0) return set;
    const SensorInfo& sensor = setup.sensor();
    if (!sensor.noise_bound_rad && !sensor.quantization_step_rad)
        throw std::invalid_argument(
            "kalman: no measurement variance: r = 0 and the sensor declares no noise bound; set "
            "r=<rad^2> (e.g. --set r=0.000225) or give the sensor's noise bound (--noise-bound)");
    const double d = sensor.noise_bound_rad.value_or(0.0);
    const double s = sensor.quantization_step_rad.value_or(0.0);
    const double r = d * d / 3.0 + s * s / 12.0;
    if (!(r > 0.0))
        throw std::invalid_argument(
            "kalman: the sensor declares no noise and no quantization, so R would be 0; set "
            "r=<rad^2>");
    return r;
}

kalman::NoiseModel noise_model(const Setup& setup) {
    const double value = setup.parameter("noise_model");
    if (value != 0.0 && value != 1.0)
        throw std::invalid_argument("kalman: noise_model must be 0 (per-step) or 1 (continuous "
                                    "white jerk), got " + number(value));
    return static_cast<kalman::NoiseModel>(static_cast<int>(value));
}

class KalmanFilter final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.0.0";
        info.description =
            "Triple-integrator Kalman filter per joint (angle, velocity, acceleration); reports "
            "variances";
        info.is_causal = true;
        info.reports_variance = true;
        info.warmup_samples = 50;  // the gain is within 1 % of steady state after 40 at 50 Hz
        info.parameters = {
            {"q", "(rad/s^2)^2", 0.01, 0.0, 1e12,
             "noise_model 0: Q = diag(0, 0, q) per nominal step T (scaled by dt/T for other steps)"},
            {"noise_model", "", 0.0, 0.0, 1.0,
             "0 = the paper's per-step Q = diag(0, 0, q); 1 = continuous white jerk with density "
             "q_c"},
            {"q_c", "(rad/s^3)^2/Hz", 0.5, 0.0, 1e15,
             "noise_model 1: white-jerk spectral density; 0.5 gives the same filter as q = 0.01 "
             "at 50 Hz"},
            {"r", "rad^2", 0.0, 0.0, 1e6,
             "measurement variance R; 0 = from the sensor: d^2/3 + step^2/12"},
            {"initial_velocity_std", "rad/s", 10.0, 0.0, 1e6,
             "standard deviation of the initial velocity (0) in P0"},
            {"initial_acceleration_std", "rad/s^2", 100.0, 0.0, 1e9,
             "standard deviation of the initial acceleration (0) in P0"},
        };
        return info;
    }

    explicit KalmanFilter(const Setup& setup)
        : r_(measurement_variance(setup)),
          angle_(setup.joint_count()), velocity_(setup.joint_count()),
          acceleration_(setup.joint_count()) {
        noise_.model = noise_model(setup);
        noise_.q = setup.parameter("q");
        noise_.q_c = setup.parameter("q_c");
        noise_.nominal_period_s = setup.nominal_period_s();
        const double sv = setup.parameter("initial_velocity_std");
        const double sa = setup.parameter("initial_acceleration_std");
        covariance_ = kalman::Vector3(r_, sv * sv, sa * sa).asDiagonal();
    }

    void update(const Sample& sample, Estimate& estimate) override {
        check(sample);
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
            if (dt != step_s_) {  // irregular steps rebuild F and Q; regular ones reuse them
                step_s_ = dt;
                transition_ = kalman::transition(dt);
                process_noise_ = noise_.over(dt);
            }
            const kalman::Vector3 gain =
                kalman::predict_and_correct(covariance_, transition_, process_noise_, r_);
            const double k0 = gain[0], k1 = gain[1], k2 = gain[2];
            const double half_dt2 = 0.5 * dt * dt;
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
        const double p_angle = covariance_(0, 0), p_velocity = covariance_(1, 1),
                     p_acceleration = covariance_(2, 2);
        for (std::size_t c = 0; c < joints; ++c) {
            estimate.position_rad[c] = angle_[c];
            estimate.velocity_rad_s[c] = velocity_[c];
            estimate.acceleration_rad_s2[c] = acceleration_[c];
            estimate.position_variance[c] = p_angle;
            estimate.velocity_variance[c] = p_velocity;
            estimate.acceleration_variance[c] = p_acceleration;
        }
    }

private:
    void check(const Sample& sample) const {
        if (!std::isfinite(sample.time_s))
            throw std::invalid_argument("kalman: the timestamp is not finite");
        if (started_ && !(sample.time_s > previous_time_s_))
            throw std::invalid_argument("kalman: timestamps must strictly increase: t = " +
                                        number(sample.time_s) + " s after " +
                                        number(previous_time_s_) + " s");
        for (std::size_t c = 0; c < sample.position_rad.size(); ++c)
            if (!std::isfinite(sample.position_rad[c]))
                throw std::invalid_argument("kalman: the position of joint " +
                                            std::to_string(c + 1) + " is not finite at t = " +
                                            number(sample.time_s) + " s");
    }

    kalman::ProcessNoise noise_;
    double r_;  // rad^2
    kalman::Matrix3 covariance_;
    kalman::Matrix3 transition_ = kalman::Matrix3::Identity();
    kalman::Matrix3 process_noise_ = kalman::Matrix3::Zero();
    double step_s_ = -1.0;  // the dt that transition_ and process_noise_ were built for
    std::vector<double> angle_, velocity_, acceleration_;  // rad, rad/s, rad/s^2 per joint
    double previous_time_s_ = 0.0;
    bool started_ = false;
};

}  // namespace

ESTBENCH_PLUGIN(KalmanFilter)
