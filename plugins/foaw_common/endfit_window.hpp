// End-fit FOAW window choice (Janabi-Sharifi, Hayward and Chen 2000), in two algorithms with
// bit-identical outputs:
//
//   plain, O(n^2) per sample:   for i = 1, 2, ..., n:
//       b_i = (x_k - x_{k-i}) / (t_k - t_{k-i})
//       window i passes when |x_{k-j} - (x_k - b_i (t_k - t_{k-j}))| <= d for j = 1..i-1
//       (i = 1 has no such j and always passes); at the first window that fails, return the
//       slope of the previous one; if every window up to the cap passes, return b_n.
//
//   incremental, O(n) per sample: sample j passes exactly when b lies in an interval
//       [lo_j, hi_j] ~ [(x_k - x_{k-j} - d) / dt_j, (x_k - x_{k-j} + d) / dt_j],
//       so window i passes when b_i lies in the intersection of the intervals of j < i, which
//       grows by one interval per window: keep its running max(lo) and min(hi).
//
// Why the outputs are identical and not merely close. The computed residual
//   F_j(b) = fl(x_{k-j} - fl(x_k - fl(b * dt_j)))
// is a non-decreasing function of b (each rounded operation is monotonic), so the set of
// doubles b that pass sample j is exactly an interval. Its computed end points lo_j, hi_j are
// within 4.1 u A_j / dt_j of the real ones, and F_j is within 5.1 u A_j of the exact residual,
// where u = 2^-53 and A_j = |x_k| + |x_{k-j}| + d. The incremental algorithm widens and
// narrows each interval by m_j = 2^-48 A_j / dt_j (= 32 u A_j / dt_j, three times the sum of
// those errors): a slope inside every narrowed interval certainly passes the plain test, a slope
// outside some widened interval certainly fails it, and a slope in between (a sample within
// about 1e-14 of its band edge, which quantized data produce often) is decided by running the
// plain test of that window. The plain test therefore decides every window whose outcome the
// interval arithmetic cannot guarantee, and both algorithms return the same window and the
// same slope, computed by the same expression. This needs IEEE double arithmetic without
// contraction into fused multiply-adds (-ffp-contract=off) or extended precision.
#pragma once

#include "foaw_common/sample_history.hpp"
#include "foaw_common/window_choice.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace estbench::foaw {

// The slope of window i, as both algorithms compute it.
inline double endfit_slope(const SeriesWindow& w, std::size_t i) {
    return (w.value[0] - w.value[i]) / w.dt[i];
}

// The plain O(n^2) reference.
inline WindowChoice endfit_plain(const SeriesWindow& w, double band) {
    WindowChoice choice{endfit_slope(w, 1), 1, 0};
    for (std::size_t i = 2; i <= w.intervals; ++i) {
        const double slope = endfit_slope(w, i);
        if (!anchored_line_passes(w.value, w.dt, slope, i, band)) break;
        choice.slope = slope;
        choice.intervals = static_cast<std::uint32_t>(i);
    }
    return choice;
}

// The running intersection of the slope intervals of samples 1..j, each widened (the "plus" and
// "minus" ends) by its rounding margin.
class SlopeIntervals {
public:
    enum class Verdict { passes, fails, undecided };

    // 32 u with u = 2^-53: the relative margin. The floor covers underflow to subnormals.
    static constexpr double kMarginScale = 0x1p-48;
    static constexpr double kMarginFloor = 1e-300;

    void add(double x_newest, double x_j, double band, double inv_dt_j) {
        const double rise = x_newest - x_j;
        const double lo = (rise - band) * inv_dt_j;
        const double hi = (rise + band) * inv_dt_j;
        const double margin =
            (kMarginScale * ((std::fabs(x_newest) + std::fabs(x_j)) + band) + kMarginFloor) *
            inv_dt_j;
        lo_plus_ = std::max(lo_plus_, lo + margin);
        lo_minus_ = std::max(lo_minus_, lo - margin);
        hi_minus_ = std::min(hi_minus_, hi - margin);
        hi_plus_ = std::min(hi_plus_, hi + margin);
    }

    Verdict classify(double slope) const {
        if (slope >= lo_plus_ && slope <= hi_minus_) return Verdict::passes;
        if (slope < lo_minus_ || slope > hi_plus_) return Verdict::fails;
        return Verdict::undecided;
    }

private:
    static constexpr double kInf = std::numeric_limits<double>::infinity();
    double lo_plus_ = -kInf;
    double lo_minus_ = -kInf;
    double hi_minus_ = kInf;
    double hi_plus_ = kInf;
};

// The O(n) algorithm: same window, same slope as endfit_plain for every input.
inline WindowChoice endfit_incremental(const SeriesWindow& w, double band) {
    const double x_newest = w.value[0];
    WindowChoice choice{endfit_slope(w, 1), 1, 0};
    SlopeIntervals intervals;
    for (std::size_t i = 2; i <= w.intervals; ++i) {
        intervals.add(x_newest, w.value[i - 1], band, w.inv_dt[i - 1]);
        const double slope = endfit_slope(w, i);
        SlopeIntervals::Verdict verdict = intervals.classify(slope);
        if (verdict == SlopeIntervals::Verdict::undecided) {
            ++choice.exact_checks;
            verdict = anchored_line_passes(w.value, w.dt, slope, i, band)
                          ? SlopeIntervals::Verdict::passes
                          : SlopeIntervals::Verdict::fails;
        }
        if (verdict == SlopeIntervals::Verdict::fails) break;
        choice.slope = slope;
        choice.intervals = static_cast<std::uint32_t>(i);
    }
    return choice;
}

}  // namespace estbench::foaw
