// Adaptive Kalman filter: the 3-state (constant-acceleration) model with continuous white
// jerk of density q_c, where q_c is not set but estimated online from the innovations, by
// maximum likelihood over a sliding (exponentially forgetting) window: a bank of M filters on
// a logarithmic q_c grid, each weighted by the likelihood of its own recent innovations, and
// the output their weighted mixture (multiple-model adaptive estimation, Magill 1965; the
// innovation-likelihood estimate of Q of Mehra 1970, on a grid). Docs:
// docs/estimators/kalman_adaptive.md.
//
// Why a bank: a fixed-q filter's covariance never depends on the data, so each model's
// covariance recursion (and its Riccati steady state) is shared by every joint, exactly as in
// `kalman`; covariance matching and IMM mixing make the covariance data-dependent, one per
// joint. And a grid over 12 decades of q_c (with forgetting in seconds) needs no tuning per
// motion, rate or sensor, where a 2-3 model IMM covers only the span of its few q.
#include "kalman_common/kalman_filter.hpp"

#include <estbench/estimator.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace estbench;
using kalman::Matrix;
using kalman::Vector;

constexpr const char* kId = "kalman_adaptive";

class AdaptiveKalmanFilter final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.0.0";
        info.description =
            "Adaptive constant-acceleration Kalman filter: white-jerk density estimated online "
            "from the innovations (likelihood-weighted bank over a log grid); reports variances";
        info.is_causal = true;
        info.reports_variance = true;
        info.warmup_samples = 50;
        info.parameters = {
            {"q_c_min", "(rad/s^3)^2/Hz", 1e-2, 1e-12, 1e15,
             "smallest white-jerk density of the bank"},
            {"q_c_max", "(rad/s^3)^2/Hz", 1e10, 1e-12, 1e15,
             "largest white-jerk density of the bank (>= q_c_min)"},
            {"models", "", 7.0, 2.0, 25.0,
             "filters in the bank, log-spaced from q_c_min to q_c_max (an integer)"},
            {"memory_s", "s", 0.5, 1e-6, 1e6,
             "time constant of the innovation likelihood's exponential forgetting"},
            {"r", "rad^2", 0.0, 0.0, 1e6,
             "measurement variance R; 0 = from the sensor: d^2/3 + step^2/12"},
            {"initial_velocity_std", "rad/s", 10.0, 0.0, 1e6,
             "standard deviation of the initial velocity (0) in P0"},
            {"initial_acceleration_std", "rad/s^2", 100.0, 0.0, 1e9,
             "standard deviation of the initial acceleration (0) in P0"},
        };
        return info;
    }

    explicit AdaptiveKalmanFilter(const Setup& setup)
        : joints_(setup.joint_count()), memory_s_(setup.parameter("memory_s")) {
        const double low = setup.parameter("q_c_min"), high = setup.parameter("q_c_max");
        const double count = setup.parameter("models");
        if (!(high >= low))
            throw std::invalid_argument(std::string(kId) + ": q_c_max (" + kalman::number(high) +
                                        ") must be at least q_c_min (" + kalman::number(low) + ")");
        if (count != std::floor(count))
            throw std::invalid_argument(std::string(kId) + ": models must be an integer, got " +
                                        kalman::number(count));
        const double r = kalman::measurement_variance(setup, kId);
        const Matrix<3> p0 = kalman::initial_covariance<3>(setup, r);
        const int m_count = static_cast<int>(count);
        for (int m = 0; m < m_count; ++m) {
            kalman::ProcessNoise<3> noise;
            noise.model = kalman::NoiseModel::continuous;
            noise.q_c = low * std::pow(high / low, m / (count - 1.0));
            noise.nominal_period_s = setup.nominal_period_s();
            models_.push_back({kalman::CovarianceTrack<3>(kId, noise, r, p0, true,
                                                          setup.nominal_period_s()),
                               std::vector<double>(3 * joints_, 0.0)});
        }
        log_weight_.assign(models_.size() * joints_, 0.0);
        weight_.assign(models_.size() * joints_, 1.0 / static_cast<double>(models_.size()));
    }

    void update(const Sample& sample, Estimate& estimate) override {
        check(sample);
        const std::size_t joints = joints_, models = models_.size();
        if (!started_) {
            for (Model& model : models_)
                for (std::size_t c = 0; c < joints; ++c) model.state[c] = sample.position_rad[c];
            started_ = true;
        } else {
            const double dt = sample.time_s - previous_time_s_;
            const double forget = std::exp(-dt / memory_s_);
            for (std::size_t m = 0; m < models; ++m) {
                Model& model = models_[m];
                const Vector<3> k = model.track.step(dt);
                const double s = model.track.innovation_variance();
                const double log_s = std::log(s), inverse_s = 1.0 / s;
                const double half_dt2 = 0.5 * dt * dt;
                double* x0 = model.state.data();
                double* x1 = x0 + joints;
                double* x2 = x1 + joints;
                double* lw = log_weight_.data() + m * joints;
                for (std::size_t c = 0; c < joints; ++c) {
                    const double angle = x0[c] + dt * x1[c] + half_dt2 * x2[c];
                    const double velocity = x1[c] + dt * x2[c];
                    const double innovation = sample.position_rad[c] - angle;
                    lw[c] = forget * lw[c] - 0.5 * (innovation * innovation * inverse_s + log_s);
                    x0[c] = angle + k[0] * innovation;
                    x1[c] = velocity + k[1] * innovation;
                    x2[c] += k[2] * innovation;
                }
            }
            normalize_weights();
        }
        previous_time_s_ = sample.time_s;
        write(estimate);
    }

private:
    struct Model {
        kalman::CovarianceTrack<3> track;
        std::vector<double> state;  // [state][joint]: angle, velocity, acceleration
    };

    void normalize_weights() {
        const std::size_t joints = joints_, models = models_.size();
        for (std::size_t c = 0; c < joints; ++c) {
            double best = log_weight_[c];
            for (std::size_t m = 1; m < models; ++m) best = std::max(best, log_weight_[m * joints + c]);
            double sum = 0.0;
            for (std::size_t m = 0; m < models; ++m) {
                // Below e^-40 of the best a weight is 0 to double precision in the sum:
                // skipping its exp keeps the cost to the few models that matter.
                const double d = log_weight_[m * joints + c] - best;
                const double w = d < -40.0 ? 0.0 : std::exp(d);
                weight_[m * joints + c] = w;
                sum += w;
            }
            for (std::size_t m = 0; m < models; ++m) weight_[m * joints + c] /= sum;
        }
    }

    // The mixture: mean = sum w_m x_m; variance = sum w_m (P_m,ii + (x_m,i - mean_i)^2).
    void write(Estimate& estimate) const {
        const std::size_t joints = joints_;
        std::span<double> mean[3] = {estimate.position_rad, estimate.velocity_rad_s,
                                     estimate.acceleration_rad_s2};
        std::span<double> variance[3] = {estimate.position_variance, estimate.velocity_variance,
                                         estimate.acceleration_variance};
        for (int i = 0; i < 3; ++i)
            for (std::size_t c = 0; c < joints; ++c) {
                double sum = 0.0;
                for (std::size_t m = 0; m < models_.size(); ++m)
                    sum += weight_[m * joints + c] * models_[m].state[i * joints + c];
                mean[i][c] = sum;
            }
        if (variance[0].empty()) return;
        for (int i = 0; i < 3; ++i)
            for (std::size_t c = 0; c < joints; ++c) {
                double sum = 0.0;
                for (std::size_t m = 0; m < models_.size(); ++m) {
                    const double spread = models_[m].state[i * joints + c] - mean[i][c];
                    sum += weight_[m * joints + c] *
                           (models_[m].track.covariance()(i, i) + spread * spread);
                }
                variance[i][c] = sum;
            }
    }

    void check(const Sample& sample) const {
        if (!std::isfinite(sample.time_s))
            throw std::invalid_argument(std::string(kId) + ": the timestamp is not finite");
        if (started_ && !(sample.time_s > previous_time_s_))
            throw std::invalid_argument(std::string(kId) +
                                        ": timestamps must strictly increase: t = " +
                                        kalman::number(sample.time_s) + " s after " +
                                        kalman::number(previous_time_s_) + " s");
        for (std::size_t c = 0; c < sample.position_rad.size(); ++c)
            if (!std::isfinite(sample.position_rad[c]))
                throw std::invalid_argument(std::string(kId) + ": the position of joint " +
                                            std::to_string(c + 1) + " is not finite at t = " +
                                            kalman::number(sample.time_s) + " s");
    }

    std::size_t joints_;
    double memory_s_;
    std::vector<Model> models_;
    std::vector<double> log_weight_;  // [model][joint]: forgetting sum of log-likelihoods
    std::vector<double> weight_;      // [model][joint]: normalized
    double previous_time_s_ = 0.0;
    bool started_ = false;
};

}  // namespace

ESTBENCH_PLUGIN(AdaptiveKalmanFilter)
