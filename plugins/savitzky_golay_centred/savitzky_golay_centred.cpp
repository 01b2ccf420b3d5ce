// Centred Savitzky-Golay smoother (Savitzky & Golay 1964; Schafer 2011): at every sample t_i of
// the whole log, a least-squares polynomial of order p (2 or 3) is fitted to the positions whose
// times lie in the window [t_i - w/2, t_i + w/2], and its value, slope and curvature at t_i are
// the position, velocity and acceleration estimates. The fit uses the actual sample times, so
// irregular steps and gaps need no special case; near the log's ends the window is clipped to
// the log (shorter and one-sided there). A non-causal estimator: it needs the samples after t_i,
// so it is an ABI 1.1 LogEstimator. Equations and conventions: docs/estimators/savitzky_golay_centred.md.
#include <estbench/estimator.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>

namespace {

constexpr int kMaxOrder = 3;

// Right-hand sides of the normal equations, one column per joint (rows 0..P used).
using RightHandSides = Eigen::Matrix<double, kMaxOrder + 1, Eigen::Dynamic>;

// Fits a polynomial of order P to samples lo..hi of every joint on s = (t - t_i) / scale and
// writes its value and first two derivatives at t_i (s = 0). Normal equations on the scaled
// abscissa (|s| <= 1), solved by LDLT on a fixed-size (P+1)x(P+1) matrix: no allocation.
template <int P>
void fit_at(const estbench::Log& log, std::size_t i, std::size_t lo, std::size_t hi, double scale,
            RightHandSides& rhs, estbench::LogEstimate& out) {
    using Gram = Eigen::Matrix<double, P + 1, P + 1>;
    using Vector = Eigen::Matrix<double, P + 1, 1>;
    const std::size_t joints = log.joint_count();
    const double ti = log.time_s(i);
    Eigen::Matrix<double, 2 * P + 1, 1> power_sums = Eigen::Matrix<double, 2 * P + 1, 1>::Zero();
    rhs.setZero();
    for (std::size_t k = lo; k <= hi; ++k) {
        const double s = (log.time_s(k) - ti) / scale;
        double power[2 * P + 1];
        power[0] = 1.0;
        for (int m = 1; m <= 2 * P; ++m) power[m] = power[m - 1] * s;
        for (int m = 0; m <= 2 * P; ++m) power_sums(m) += power[m];
        for (std::size_t j = 0; j < joints; ++j) {
            const double y = log.position_rad(k, j);
            for (int a = 0; a <= P; ++a) rhs(a, static_cast<Eigen::Index>(j)) += power[a] * y;
        }
    }
    Gram gram;
    for (int a = 0; a <= P; ++a)
        for (int b = 0; b <= P; ++b) gram(a, b) = power_sums(a + b);
    const Eigen::LDLT<Gram> solver(gram);
    for (std::size_t j = 0; j < joints; ++j) {
        const Vector c =
            solver.solve(Vector(rhs.col(static_cast<Eigen::Index>(j)).template head<P + 1>()));
        const std::size_t at = out.index(i, j);
        out.position_rad[at] = c(0);
        out.velocity_rad_s[at] = 0.0;
        out.acceleration_rad_s2[at] = 0.0;
        if constexpr (P >= 1) out.velocity_rad_s[at] = c(1) / scale;
        if constexpr (P >= 2) out.acceleration_rad_s2[at] = 2.0 * c(2) / (scale * scale);
    }
}

// The samples [first, last] that a fit centred on sample i uses: those within half_s of t_i
// (with a relative tolerance so that a window of a whole number of periods is symmetric in
// spite of rounding), widened to the nearest `needed` samples when a gap leaves fewer.
struct WindowFinder {
    std::span<const double> t;
    double half_s;
    std::size_t needed;
    std::size_t first = 0, last = 0;  // the un-widened window of the previous call, moved on

    void find(std::size_t i, std::size_t& lo, std::size_t& hi) {
        const double reach = half_s * (1.0 + 1e-9);
        const std::size_t n = t.size();
        if (last < i) last = i;
        while (first < i && t[i] - t[first] > reach) ++first;
        while (last + 1 < n && t[last + 1] - t[i] <= reach) ++last;
        lo = first;
        hi = last;
        while (hi - lo + 1 < needed) {  // too few samples (a gap, or a short log): widen
            const bool can_left = lo > 0, can_right = hi + 1 < n;
            if (can_left && (!can_right || t[i] - t[lo - 1] <= t[hi + 1] - t[i]))
                --lo;
            else
                ++hi;
        }
    }
};

class SavitzkyGolayCentred final : public estbench::LogEstimator {
public:
    static estbench::EstimatorInfo info() {
        estbench::EstimatorInfo info;
        info.id = "savitzky_golay_centred";
        info.version = "1.0.0";
        info.description =
            "Centred Savitzky-Golay smoother: least-squares polynomial over a window in seconds "
            "(non-causal, whole log)";
        info.is_causal = false;
        info.reports_variance = false;
        info.parameters = {
            {"window_s", "s", 0.2, 1e-6, 100.0,
             "window length w: the fit at t uses the samples within t -/+ w/2",
             estbench::Tuning::log(0.02, 2.0)},
            {"order", "", 2.0, 2.0, 3.0, "polynomial order p (2 or 3)",
             estbench::Tuning::integer(2.0, 3.0)},
        };
        return info;
    }

    explicit SavitzkyGolayCentred(const estbench::Setup& setup)
        : window_s_(setup.parameter("window_s")), order_(setup.parameter("order")) {
        if (order_ != 2.0 && order_ != 3.0)
            throw std::invalid_argument("order must be 2 or 3, got " + std::to_string(order_));
    }

    void estimate_log(const estbench::Log& log, estbench::LogEstimate& out) override {
        const std::size_t n = log.sample_count();
        const int order = static_cast<int>(order_);
        WindowFinder window{log.times_s(), 0.5 * window_s_,
                            std::min<std::size_t>(static_cast<std::size_t>(order) + 1, n)};
        RightHandSides rhs(kMaxOrder + 1, static_cast<Eigen::Index>(log.joint_count()));
        for (std::size_t i = 0; i < n; ++i) {
            std::size_t lo = 0, hi = 0;
            window.find(i, lo, hi);
            // Fit on s = (t - t_i) / scale, |s| <= 1, for a well-conditioned Gram matrix.
            const double ti = log.time_s(i);
            const double scale = std::max(ti - log.time_s(lo), log.time_s(hi) - ti);
            switch (std::min<int>(order, static_cast<int>(hi - lo))) {  // < order: short logs
                case 0: fit_at<0>(log, i, lo, hi, 1.0, rhs, out); break;
                case 1: fit_at<1>(log, i, lo, hi, scale, rhs, out); break;
                case 2: fit_at<2>(log, i, lo, hi, scale, rhs, out); break;
                default: fit_at<3>(log, i, lo, hi, scale, rhs, out); break;
            }
        }
    }

private:
    double window_s_;  // s
    double order_;     // 2 or 3
};

}  // namespace

ESTBENCH_PLUGIN(SavitzkyGolayCentred)
