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
//
// Quantized sensors (issue 25): the filters assume a white measurement error of variance
// R = noise + step^2/12, but the part of a quantization error that is a function of the
// position (the staircase) stays correlated while the joint is within one step. At high rates a
// joint crosses a step only every tens to hundreds of samples, so the per-sample innovations of
// a fast model that follows the staircase are smaller than a true model's, and the likelihood,
// summed over thousands of correlated samples per memory, picks the fast model (velocity RMSE
// about 20x the best fixed filter's on a 4096-count encoder at 10 kHz). So with a declared step
// the likelihood is scored on blocks, once per block of the error's correlation time, on each
// model's prediction across the block (its predictive density given the data up to the block's
// start: independent of the earlier blocks' under the model), and the weights change only at a
// block's end. The block's length, per joint:
//   tau = min(rho (1/2 + u) step / |v| + (1 - rho) T,  (R T / q_ML)^(1/6)),  u ~ U[0, 1)
// rho the staircase's share of R (from the declared noise's characteristic function), v the
// bank's velocity, u a seeded draw that spreads the staircase's phase at the block's end over a
// step (no locking onto its period), q_ML the maximum-likelihood density (the second term is
// that filter's response time: the weights are frozen within a block). Without a declared step
// nothing changes (same bits); a block of one sample scores exactly the per-sample innovation.
// Docs: docs/estimators/kalman_adaptive.md, "Quantized sensors".
#include "kalman_common/kalman_filter.hpp"

#include <estbench/estimator.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using namespace estbench;
using kalman::Matrix;
using kalman::Vector;

constexpr const char* kId = "kalman_adaptive";

// The variance of the staircase: the part of the quantization error e = Q(x + n) - x that is a
// function of the position x, g(x) = E[e | x], over a uniform position within the step. The
// rounding error of a step s is the sawtooth sum_k (-1)^k s / (pi k) sin(2 pi k x / s); noise n
// independent of x multiplies its k-th harmonic by the noise's characteristic function
// phi(2 pi k / s), so Var g(x) = sum_k s^2 / (2 pi^2 k^2) phi_k^2 (s^2/12 without noise). The
// noise is read as measurement_variance reads it: Gaussian (sigma), uniform on [-d, d] (from the
// bound, or d = sqrt(3) std when only the std is known), none; a host that does not say the kind
// gives uniform noise on its bound (none without one).
double staircase_variance(const SensorInfo& sensor, double step) {
    enum class Shape { none, gaussian, uniform } shape = Shape::none;
    double width = 0.0;  // sigma (gaussian) or d (uniform)
    switch (sensor.noise_kind) {
        case NoiseKind::Gaussian:
            shape = Shape::gaussian;
            width = sensor.noise_std_rad.value_or(0.0);
            break;
        case NoiseKind::None:
            break;
        case NoiseKind::Uniform:
            shape = Shape::uniform;
            width = sensor.noise_bound_rad ? *sensor.noise_bound_rad
                                           : std::sqrt(3.0) * sensor.noise_std_rad.value_or(0.0);
            break;
        case NoiseKind::Unknown:
        default:
            shape = Shape::uniform;
            width = sensor.noise_bound_rad.value_or(0.0);
    }
    if (shape == Shape::none || !(width > 0.0)) return step * step / 12.0;
    // The harmonics fall as 1/k^2 (times phi_k^2 <= 1): 4096 of them leave at most 1.5e-4 of
    // s^2/12 out, far below what the block length needs.
    constexpr int kHarmonics = 4096;
    const double pi = std::numbers::pi;
    double sum = 0.0;
    for (int k = 1; k <= kHarmonics; ++k) {
        const double omega = 2.0 * pi * k / step;  // rad^-1
        double phi = 0.0;
        if (shape == Shape::gaussian) {
            phi = std::exp(-0.5 * omega * omega * width * width);
            if (phi < 1e-160) break;  // every later harmonic adds nothing
        } else {
            phi = std::sin(omega * width) / (omega * width);
        }
        sum += phi * phi / (static_cast<double>(k) * k);
    }
    return step * step / (2.0 * pi * pi) * sum;
}

class AdaptiveKalmanFilter final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.1.0";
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
        const double period = setup.nominal_period_s();
        for (int m = 0; m < m_count; ++m) {
            kalman::ProcessNoise<3> noise;
            noise.model = kalman::NoiseModel::continuous;
            noise.q_c = low * std::pow(high / low, m / (count - 1.0));
            noise.nominal_period_s = period;
            // The filter's response time 1 / omega, omega = (q_c / (R T))^(1/6): the radius of
            // its three poles (a third-order Butterworth pattern) in the continuous-time limit.
            const double response_s = std::pow(r * period / noise.q_c, 1.0 / 6.0);
            models_.push_back({kalman::CovarianceTrack<3>(kId, noise, r, p0, true, period),
                               std::vector<double>(3 * joints_, 0.0), noise.q_c, response_s,
                               {}, {}});
        }
        log_weight_.assign(models_.size() * joints_, 0.0);
        weight_.assign(models_.size() * joints_, 1.0 / static_cast<double>(models_.size()));
        // Blocks only for a quantized sensor: a declared step > 0 with a staircase left.
        const double step = setup.sensor().quantization_step_rad.value_or(0.0);
        if (step > 0.0 && std::isfinite(step)) {
            staircase_share_ = std::min(1.0, staircase_variance(setup.sensor(), step) / r);
            if (staircase_share_ > 0.0) {
                blocks_ = true;
                step_rad_ = step;
                period_s_ = period;
                r_ = r;
                block_.assign(joints_, Block{});
                status_.assign(joints_, kInside);
                one_sample_.assign(joints_, 0.0);
                forget_.assign(joints_, 1.0);
                for (Model& model : models_) {
                    model.anchor_state.assign(3 * joints_, 0.0);
                    model.anchor_covariance.assign(6 * joints_, 0.0);
                }
            }
        }
    }

    void update(const Sample& sample, Estimate& estimate) override {
        check(sample);
        const std::size_t joints = joints_, models = models_.size();
        if (!started_) {
            for (Model& model : models_)
                for (std::size_t c = 0; c < joints; ++c) model.state[c] = sample.position_rad[c];
            started_ = true;
            if (blocks_) anchor_all(sample.time_s);
        } else if (blocks_) {
            update_blocks(sample);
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
        ++sample_index_;
        write(estimate);
    }

private:
    struct Model {
        kalman::CovarianceTrack<3> track;
        std::vector<double> state;  // [state][joint]: angle, velocity, acceleration
        double q_c;                 // (rad/s^3)^2/Hz
        double response_s;          // (R T / q_c)^(1/6)
        // Quantized sensors: each joint's posterior at its block's start (the anchor).
        std::vector<double> anchor_state;       // [state][joint]
        std::vector<double> anchor_covariance;  // [joint][P00, P01, P02, P11, P12, P22]
    };

    // A joint's current likelihood block: it started (was anchored) at anchor_time_s, the
    // anchor_index-th sample, and is scored at the first sample at or past anchor_time_s +
    // horizon_s (to the nearest sample: t - anchor >= horizon - T/2).
    struct Block {
        double anchor_time_s = 0.0;
        double horizon_s = 0.0;
        std::uint64_t anchor_index = 0;
    };

    // The update on a quantized sensor: the same predict and correct for every model; a
    // joint's likelihood (and so its weights) changes only where its block ends,
    //   l_m <- exp(-(t - t_a) / memory_s) l_m - 1/2 (nu^2 / S + ln S)
    // (the forgetting over the whole block: the same l_m at every block's end as forgetting
    // per sample). A block of one sample (anchored at the previous sample) scores the
    // per-sample innovation, bit for bit the plain update's step; a longer one scores the
    // model's prediction from its anchor posterior (x_a, P_a) across the block, h = t - t_a:
    //   nu_h = y - (x_a0 + h x_a1 + h^2/2 x_a2),   S_h = f P_a f' + q_c h^5 / 20 + R,
    //   f = (1, h, h^2/2)
    // (element 00 of F(h) P_a F(h)' + Q(h)). The anchor's posterior is copied only when its
    // block outlasts one sample, at the sample after the anchor, before that sample's update
    // (the models' current posterior then).
    void update_blocks(const Sample& sample) {
        const std::size_t joints = joints_, models = models_.size();
        const double t = sample.time_s;
        const double dt = t - previous_time_s_;
        const double half_period = 0.5 * period_s_;
        const double step_forget = std::exp(-dt / memory_s_);
        bool any_long = false, any_copy = false, any_end = false;
        for (std::size_t c = 0; c < joints; ++c) {
            const Block& b = block_[c];
            const bool after_anchor = b.anchor_index + 1 == sample_index_;
            const bool ends = t - b.anchor_time_s >= b.horizon_s - half_period;
            status_[c] = ends ? (after_anchor ? kEndsOneSample : kEndsLong)
                              : (after_anchor ? kCopyAnchor : kInside);
            one_sample_[c] = status_[c] == kEndsOneSample ? 1.0 : 0.0;
            // (t - t_a = dt after one sample: the plain update's own factor, computed once.)
            forget_[c] = !ends ? 1.0 : after_anchor ? step_forget
                                                   : std::exp(-(t - b.anchor_time_s) / memory_s_);
            any_end = any_end || ends;
            any_long = any_long || status_[c] == kEndsLong;
            any_copy = any_copy || status_[c] == kCopyAnchor;
        }
        for (std::size_t m = 0; m < models; ++m) {
            Model& model = models_[m];
            if (any_copy) copy_anchors(model);
            const Vector<3> k = model.track.step(dt);
            const double s = model.track.innovation_variance();
            const double log_s = std::log(s), inverse_s = 1.0 / s;
            const double half_dt2 = 0.5 * dt * dt;
            double* lw = log_weight_.data() + m * joints;
            double* x0 = model.state.data();
            double* x1 = x0 + joints;
            double* x2 = x1 + joints;
            const double* one = one_sample_.data();
            const double* forget = forget_.data();
            for (std::size_t c = 0; c < joints; ++c) {
                const double angle = x0[c] + dt * x1[c] + half_dt2 * x2[c];
                const double velocity = x1[c] + dt * x2[c];
                const double innovation = sample.position_rad[c] - angle;
                // A one-sample block's end: forget lw - 1/2 (nu^2 / S + ln S); a longer
                // block's end: forget lw (its score is added below); inside: lw (forget = 1).
                lw[c] = forget[c] * lw[c] -
                        one[c] * (0.5 * (innovation * innovation * inverse_s + log_s));
                x0[c] = angle + k[0] * innovation;
                x1[c] = velocity + k[1] * innovation;
                x2[c] += k[2] * innovation;
            }
            if (any_long) score_long_blocks(model, t, sample.position_rad.data(), lw);
        }
        if (!any_end) return;
        for (std::size_t c = 0; c < joints; ++c)
            if (status_[c] == kEndsOneSample || status_[c] == kEndsLong) anchor(c, t);
    }

    // The blocks that end here after more than one sample: lw (already forgotten by this
    // sample's factor) += -1/2 (nu_h^2 / S_h + ln S_h), from the anchor (not the update).
    void score_long_blocks(const Model& model, double t, const double* y, double* lw) {
        const std::size_t joints = joints_;
        const double* a0 = model.anchor_state.data();
        const double* a1 = a0 + joints;
        const double* a2 = a1 + joints;
        for (std::size_t c = 0; c < joints; ++c) {
            if (status_[c] != kEndsLong) continue;
            const double h = t - block_[c].anchor_time_s;
            const double half_h2 = 0.5 * h * h;
            const double* p = model.anchor_covariance.data() + 6 * c;
            const double predicted = a0[c] + h * a1[c] + half_h2 * a2[c];
            const double s_h = p[0] + 2.0 * h * p[1] + h * h * (p[2] + p[3]) + h * h * h * p[4] +
                               half_h2 * half_h2 * p[5] + model.q_c * h * h * h * h * h / 20.0 +
                               r_;
            const double nu = y[c] - predicted;
            lw[c] += -0.5 * (nu * nu / s_h + std::log(s_h));
        }
    }

    // Stores the model's current posterior (state and covariance) as the anchor of every joint
    // whose block started at the previous sample and goes on.
    void copy_anchors(Model& model) {
        const std::size_t joints = joints_;
        const Matrix<3>& p = model.track.covariance();
        for (std::size_t c = 0; c < joints; ++c) {
            if (status_[c] != kCopyAnchor) continue;
            for (int i = 0; i < 3; ++i)
                model.anchor_state[i * joints + c] = model.state[i * joints + c];
            double* out = model.anchor_covariance.data() + 6 * c;
            out[0] = p(0, 0);
            out[1] = p(0, 1);
            out[2] = p(0, 2);
            out[3] = p(1, 1);
            out[4] = p(1, 2);
            out[5] = p(2, 2);
        }
    }

    // Joint c's block ended: its weights from the new likelihoods (as normalize_joint), and
    // its next block, from this sample, with the length of the error's correlation time at the
    // bank's velocity v,
    //   rho (1/2 + u) step / |v| + (1 - rho) T,   u uniform on [0, 1)
    // (the staircase is correlated while the joint is within one step, step / |v|; the rest of
    // the error is white, one sample; weighted by their shares of R), at most the response time
    // of the maximum-likelihood model (the largest l_m; ties: the slowest). The draw u spreads
    // the staircase's phase at the block's end over a whole step: at a steady speed the errors
    // scored at successive ends are then independent (a fixed length would lock onto the
    // staircase's period, and a length of exactly one step scores the same error every time).
    void anchor(std::size_t c, double t) {
        const std::size_t joints = joints_, models = models_.size();
        std::size_t best = 0;
        for (std::size_t m = 1; m < models; ++m)
            if (log_weight_[m * joints + c] > log_weight_[best * joints + c]) best = m;
        const double top = log_weight_[best * joints + c];
        double sum = 0.0;
        for (std::size_t m = 0; m < models; ++m) {
            const double d = log_weight_[m * joints + c] - top;
            const double w = d < -40.0 ? 0.0 : std::exp(d);  // as in normalize_joint
            weight_[m * joints + c] = w;
            sum += w;
        }
        double velocity = 0.0;
        for (std::size_t m = 0; m < models; ++m) {
            weight_[m * joints + c] /= sum;
            velocity += weight_[m * joints + c] * models_[m].state[joints + c];
        }
        const double speed = std::fabs(velocity);
        const double u = next_uniform();
        const double crossing = speed > 0.0 ? staircase_share_ * (0.5 + u) * step_rad_ / speed
                                            : std::numeric_limits<double>::infinity();
        Block& b = block_[c];
        b.anchor_time_s = t;
        b.anchor_index = sample_index_;
        b.horizon_s = std::min(crossing + (1.0 - staircase_share_) * period_s_,
                               models_[best].response_s);
    }

    // u of the block lengths: splitmix64 (Steele, Lea and Flood 2014) from a fixed seed, one
    // draw per block in the order the blocks start, so that a log always gives the same
    // estimates.
    double next_uniform() {
        std::uint64_t z = (random_state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        z ^= z >> 31;
        return static_cast<double>(z >> 11) * 0x1p-53;  // [0, 1)
    }

    // The first sample: every joint's first block starts here, with equal weights.
    void anchor_all(double t) {
        for (std::size_t c = 0; c < joints_; ++c) anchor(c, t);
    }

    void normalize_weights() {
        for (std::size_t c = 0; c < joints_; ++c) normalize_joint(c);
    }

    void normalize_joint(std::size_t c) {
        const std::size_t joints = joints_, models = models_.size();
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
    std::uint64_t sample_index_ = 0;  // samples consumed before this one
    bool started_ = false;
    // Quantized sensors (blocks_): the declared step, the staircase's share of R, T, R, and
    // each joint's block.
    bool blocks_ = false;
    double step_rad_ = 0.0;
    double staircase_share_ = 0.0;
    double period_s_ = 0.0;
    double r_ = 0.0;
    std::vector<Block> block_;
    // Per joint at this sample: its block ends after one sample, ends after more, goes on
    // after its anchor sample (copy the anchor), or goes on; one_sample_ = 1 for the first.
    enum Status : unsigned char { kInside, kEndsOneSample, kEndsLong, kCopyAnchor };
    std::vector<Status> status_;
    std::vector<double> one_sample_;
    std::vector<double> forget_;  // exp(-(t - t_a) / memory_s) where a block ends, else 1
    std::uint64_t random_state_ = 0;  // next_uniform's splitmix64 state (fixed seed 0)
};

}  // namespace

ESTBENCH_PLUGIN(AdaptiveKalmanFilter)
