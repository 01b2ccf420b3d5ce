// Causal Savitzky-Golay differentiator: at every sample t_k, the least-squares polynomial of
// order p (2 or 3) through the samples of the last window_s seconds, at their actual times,
// evaluated at t_k: position p(t_k), velocity p'(t_k), acceleration p''(t_k).
//
// O(1) amortized per joint-sample: the fit needs only the moments sum u^m (m <= 2p, shared by
// every joint) and sum u^a (y - y_ref) (a <= p, per joint) over the window, with
// u = (t - anchor) / scale. They are running sums: a new sample is added, a sample that leaves
// the window is subtracted. Every time the newest sample is more than `scale` past the anchor,
// or the window spans less than a quarter of `scale` (start-up, after a gap), the sums are
// recomputed from the buffered samples with anchor = t_k, scale = the window's span and
// y_ref = y_k: so every u stays in [-1, 1] (a well-conditioned moment matrix), rounding errors of
// the add/subtract never accumulate over more than one window, and positions are summed as
// small differences. The recomputation is O(window) once per window length: O(1) amortized.
// See docs/estimators/savitzky_golay.md.
#include "causal_common/sample_checks.hpp"
#include "sample_ring.hpp"

#include <estbench/estimator.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include <array>
#include <cmath>
#include <stdexcept>
#include <variant>
#include <vector>

namespace {

using namespace estbench;
using estbench::savitzky_golay::SampleRing;

constexpr const char* kId = "savitzky_golay";

template <int Order>
class WindowFit {
public:
    static constexpr int kCoefficients = Order + 1;
    static constexpr int kMoments = 2 * Order + 1;

    WindowFit(std::size_t joints, double window_s, double tolerance_s)
        : ring_(joints), joints_(joints), window_s_(window_s), tolerance_s_(tolerance_s),
          data_moment_(joints * kCoefficients, 0.0), reference_rad_(joints, 0.0) {}

    void update(const Sample& sample, Estimate& estimate) {
        const double t = sample.time_s;
        ring_.push_back(t, sample.position_rad);
        if (ring_.size() == 1) {
            anchor_s_ = t;
            scale_s_ = window_s_;
            for (std::size_t c = 0; c < joints_; ++c) reference_rad_[c] = sample.position_rad[c];
        }
        accumulate(ring_.size() - 1, 1.0);
        // Samples older than the window leave the sums; the ring keeps the newest p + 1 samples
        // even when they are older (a gap longer than the window) so the fit stays determined.
        while (first_ + 1 < ring_.size() && t - ring_.time_s(first_) > window_s_ + tolerance_s_) {
            accumulate(first_, -1.0);
            ++first_;
        }
        while (first_ > 0 && ring_.size() > static_cast<std::size_t>(kCoefficients)) {
            ring_.pop_front();
            --first_;
        }
        const double span_s = t - ring_.time_s(first_);
        if (t - anchor_s_ > scale_s_ || span_s < 0.25 * scale_s_) reanchor(span_s);
        if (ring_.size() - first_ >= static_cast<std::size_t>(kCoefficients) && fit_from_sums(t, estimate))
            return;
        fit_newest_samples(estimate);
    }

private:
    using Square = Eigen::Matrix<double, kCoefficients, kCoefficients>;
    using Basis = Eigen::Matrix<double, kCoefficients, 3>;

    // Adds (sign +1) or removes (sign -1) ring sample i to or from the moments.
    void accumulate(std::size_t i, double sign) {
        const double u = (ring_.time_s(i) - anchor_s_) / scale_s_;
        std::array<double, kMoments> power;
        power[0] = sign;
        for (int m = 1; m < kMoments; ++m) power[m] = power[m - 1] * u;
        for (int m = 0; m < kMoments; ++m) time_moment_[m] += power[m];
        const double* y = ring_.position_rad(i);
        for (std::size_t c = 0; c < joints_; ++c) {
            const double d = y[c] - reference_rad_[c];
            double* moment = &data_moment_[c * kCoefficients];
            for (int a = 0; a < kCoefficients; ++a) moment[a] += power[a] * d;
        }
    }

    void reanchor(double span_s) {
        const std::size_t newest = ring_.size() - 1;
        anchor_s_ = ring_.time_s(newest);
        scale_s_ = span_s > 0.0 ? std::min(span_s, window_s_) : window_s_;
        for (std::size_t c = 0; c < joints_; ++c) reference_rad_[c] = ring_.position_rad(newest)[c];
        time_moment_.fill(0.0);
        std::fill(data_moment_.begin(), data_moment_.end(), 0.0);
        for (std::size_t i = first_; i < ring_.size(); ++i) accumulate(i, 1.0);
    }

    // The fit from the moments: solve the normal equations A w = e once per sample for the
    // three evaluation functionals (value, first and second derivative at t_k); each joint is
    // then three dot products with its data moments.
    bool fit_from_sums(double t, Estimate& estimate) {
        Square normal;
        for (int a = 0; a < kCoefficients; ++a)
            for (int b = 0; b < kCoefficients; ++b) normal(a, b) = time_moment_[a + b];
        const Eigen::LLT<Square> factor(normal);
        if (factor.info() != Eigen::Success) return false;
        const double u = (t - anchor_s_) / scale_s_;
        Basis basis = Basis::Zero();
        double power = 1.0;  // u^a
        for (int a = 0; a < kCoefficients; ++a) {
            basis(a, 0) = power;
            if (a + 1 < kCoefficients) basis(a + 1, 1) = (a + 1) * power / scale_s_;
            if (a + 2 < kCoefficients)
                basis(a + 2, 2) = (a + 2) * (a + 1) * power / (scale_s_ * scale_s_);
            power *= u;
        }
        const Basis weights = factor.solve(basis);
        for (std::size_t c = 0; c < joints_; ++c) {
            const Eigen::Map<const Eigen::Matrix<double, kCoefficients, 1>> moment(
                &data_moment_[c * kCoefficients]);
            estimate.position_rad[c] = reference_rad_[c] + weights.col(0).dot(moment);
            estimate.velocity_rad_s[c] = weights.col(1).dot(moment);
            estimate.acceleration_rad_s2[c] = weights.col(2).dot(moment);
        }
        return true;
    }

    // Fewer than p + 1 samples exist (start-up): the polynomial of degree m - 1 through the m
    // samples there are, centred at t_k and scaled by their span. Velocity is 0 with one
    // sample, acceleration 0 with fewer than three. Also the fallback if the moments fail.
    void fit_newest_samples(Estimate& estimate) {
        const std::size_t n = ring_.size();
        const std::size_t m = std::min<std::size_t>(n, kCoefficients);
        const double t = ring_.time_s(n - 1);
        const double span_s = m > 1 ? t - ring_.time_s(n - m) : 1.0;
        Eigen::MatrixXd vandermonde(m, m);
        for (std::size_t i = 0; i < m; ++i) {
            const double u = (ring_.time_s(n - m + i) - t) / span_s;
            double power = 1.0;
            for (std::size_t a = 0; a < m; ++a, power *= u) vandermonde(i, a) = power;
        }
        const Eigen::PartialPivLU<Eigen::MatrixXd> lu(vandermonde);
        Eigen::VectorXd values(m);
        for (std::size_t c = 0; c < joints_; ++c) {
            const double newest = ring_.position_rad(n - 1)[c];
            for (std::size_t i = 0; i < m; ++i) values[i] = ring_.position_rad(n - m + i)[c] - newest;
            const Eigen::VectorXd coefficient = lu.solve(values);
            estimate.position_rad[c] = newest + coefficient[0];
            estimate.velocity_rad_s[c] = m > 1 ? coefficient[1] / span_s : 0.0;
            estimate.acceleration_rad_s2[c] = m > 2 ? 2.0 * coefficient[2] / (span_s * span_s) : 0.0;
        }
    }

    SampleRing ring_;
    std::size_t joints_;
    double window_s_, tolerance_s_;
    std::size_t first_ = 0;  // ring index of the oldest sample inside the window (in the sums)
    double anchor_s_ = 0.0, scale_s_ = 1.0;
    std::array<double, kMoments> time_moment_{};  // sum over the window of u^m
    std::vector<double> data_moment_;              // [joint * (p + 1) + a]: sum of u^a (y - y_ref)
    std::vector<double> reference_rad_;            // y_ref per joint (the newest y at the anchor)
};

int checked_order(const Setup& setup) {
    const double order = setup.parameter("order");
    if (order != 2.0 && order != 3.0)
        throw std::invalid_argument(std::string(kId) + ": order must be 2 or 3, got " +
                                    causal::number(order));
    return static_cast<int>(order);
}

class SavitzkyGolay final : public Estimator {
public:
    static EstimatorInfo info() {
        EstimatorInfo info;
        info.id = kId;
        info.version = "1.0.0";
        info.description =
            "Causal Savitzky-Golay: least-squares polynomial (order 2 or 3) over the last "
            "window_s seconds at the actual sample times, differentiated at the newest sample";
        info.is_causal = true;
        info.reports_variance = false;
        info.warmup_samples = 4;  // before p + 1 samples the fit has a lower degree
        info.parameters = {
            {"window_s", "s", 0.4, 1e-6, 1e3,
             "window length: samples with t_k - t_j <= window_s are fitted (never fewer than "
             "order + 1 samples)", Tuning::log(0.02, 2.0)},
            {"order", "", 2.0, 2.0, 3.0, "polynomial order, 2 or 3", Tuning::integer(2.0, 3.0)},
        };
        return info;
    }

    explicit SavitzkyGolay(const Setup& setup) : fit_(make_fit(setup)) {}

    void update(const Sample& sample, Estimate& estimate) override {
        causal::check_sample(kId, sample, started_, previous_time_s_);
        started_ = true;
        previous_time_s_ = sample.time_s;
        std::visit([&](auto& fit) { fit.update(sample, estimate); }, fit_);
    }

private:
    using Fit = std::variant<WindowFit<2>, WindowFit<3>>;

    static Fit make_fit(const Setup& setup) {
        const double window_s = setup.parameter("window_s");
        // A sample exactly window_s old belongs to the window, whatever the rounding of the
        // timestamps: the tolerance is a millionth of the nominal period.
        const double tolerance_s = 1e-6 * causal::nominal_period(kId, setup);
        if (checked_order(setup) == 2) return WindowFit<2>(setup.joint_count(), window_s, tolerance_s);
        return Fit(std::in_place_index<1>, setup.joint_count(), window_s, tolerance_s);
    }

    Fit fit_;
    bool started_ = false;
    double previous_time_s_ = 0.0;
};

}  // namespace

ESTBENCH_PLUGIN(SavitzkyGolay)
