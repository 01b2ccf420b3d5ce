// Best-fit FOAW window choice: the slope of window i is the least-squares slope through the
// i + 1 samples x_k .. x_{k-i} at their actual times,
//
//   b_i = (n S_tx - S_t S_x) / (n S_tt - S_t^2),  n = i + 1,
//
// with sums over j = 0..i of tau_j = t_{k-j} - t_k and xi_j = x_{k-j} - x_k (relative to the
// newest sample, for conditioning). For equal steps T this is the seed paper's equation (17),
// 6 (n' sum x_{k-j} - 2 sum j x_{k-j}) / (T n' (n'+1) (n'+2)) with n' = i.
//
// The seed paper does not say which line the band test uses; both published conventions:
//   least_squares_line (default; Kikuuwe's foaw.m, iCub's AWLinEstimator): the least-squares
//       line itself, a_i + b_i tau, tested at every sample j = 0..i;
//   anchored_at_newest (Sinclair's cvelocity.c, phobos): the line through x_k with slope b_i,
//       tested at j = 1..i-1, like end-fit.
// Window i = 1 always passes. At the first window that fails, the previous window's slope is
// returned.
//
// Two algorithms with identical outputs (same window, same slope, for every input):
//
//   plain, O(n^2) per sample: every residual of every window, as defined above.
//
//   incremental, O(n log n) per sample (amortized O(1) per window, plus two O(log n) queries
//       for a window the running bounds below cannot pass; windows up to kPlainWindows = 16 are
//       tested plainly, which is cheaper that short):
//       both band tests are "every residual r_j = xi_j + b_i dt_j - a_i lies in [-d, d]" (a_i
//       the intercept at t_k; a_i = 0 for the anchored line), i.e.
//           max_j (xi_j + b_i dt_j) - a_i <= d   and   min_j (xi_j + b_i dt_j) - a_i >= -d,
//       a support query of the points (dt_j, xi_j) in the direction (b_i, 1). The points arrive
//       in increasing dt (going back in time), so their upper and lower convex hulls grow by
//       Andrew's monotone chain (support_chain.hpp) and the extremes are found on the hulls.
//
// Why the outputs are identical and not merely close. Every quantity the plain test compares
// is computed from the same doubles the queries see, each with a handful of roundings: the
// plain residual is within 5 u S of its exact value, the query's value within 2 u S per hull
// vertex the rounded turn tests may have misjudged (at most n of them) -- u = 2^-53 and
//   S = Y + |a_i| + |b_i| dt_i + d  (+ 2|x_k| + Y for the anchored line, whose residual
//       fl(x_{k-j} - fl(x_k - fl(b dt_j))) rounds at the magnitude of the positions),
//   Y = max_j |xi_j|.
// The incremental test widens and narrows the band by m = 2^-40 (n + 4) S, several hundred
// times that error sum: extremes inside the narrowed band certainly pass the plain test,
// extremes outside the widened band certainly fail it, and a window in between (a residual
// within about 1e-12 S of the band edge, which quantized data produce) is decided by running
// the plain test of that window. The hulls' intercept is fl(fl(S_x - b S_t) * fl(1/n)), within
// 2 u |a_i| of the plain test's fl(fl(S_x - b S_t) / n): one more term of the error sum, far
// below m (S >= |a_i|), so the certain decisions stay certain. As for end-fit (endfit_window.hpp), this needs IEEE double
// arithmetic without contraction into fused multiply-adds (-ffp-contract=off).
//
// Running bounds: most windows pass far inside the band, and a pass needs only an upper bound
// on the maximum and a lower bound on the minimum, not the extremes themselves. Going from
// window i-1 to window i the slope changes by b_i - b_{i-1}, and every sample already covered
// has an age 0 <= dt_j <= dt_p (p: the previous window's newest sample; the ages
// fl(t_k - t_{k-j}) do not decrease with j, as rounding is monotone), so
//   max_j (xi_j + b_i dt_j) <= max_j (xi_j + b_{i-1} dt_j) + max(0, (b_i - b_{i-1}) dt_p),
// and the same downwards for the minimum; the window's one new sample is then taken in with
// its own value. The bounds start at the first hull window from that window's samples, and
// restart from the hulls' answers whenever the hulls are queried. Their rounding is carried
// explicitly: `error` grows by 8 u times the magnitudes each step rounds (a handful of
// roundings each), starts at 8 u S (from the samples: two roundings of at most S each) or at
// 8 u (i + 1) S (from the hulls: 2 u S per vertex), so upper + error and lower - error
// certainly enclose the exact extremes. A window passes on the bounds alone when they lie
// inside the band narrowed by m: the plain test then certainly passes, by the argument above
// (its residuals are within 5 u S of the exact ones, the bound comparison rounds a few more
// times at magnitudes below S, all far below m). Otherwise the hulls, which are grown only
// when queried (the samples not yet in them first, amortized O(1) each), decide as above.
// Same choices, and no hull work on the windows that pass clearly: the worst case (every
// window passing) costs about the same per window at cap 256 as at cap 16.
#pragma once

#include "foaw_common/band_lanes.hpp"
#include "foaw_common/sample_history.hpp"
#include "foaw_common/support_chain.hpp"
#include "foaw_common/window_choice.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <vector>

namespace estbench::foaw {

enum class BandTest { least_squares_line = 0, anchored_at_newest = 1 };

// The running sums of window i and its least-squares line, as both algorithms compute them.
class LeastSquaresSums {
public:
    // Adds sample i (tau = -dt_i, xi = x_{k-i} - x_k) and returns window i's slope.
    double add(double tau, double xi, std::size_t i) {
        accumulate(tau, xi, i);
        slope_ = numerator() / denominator();
        return slope_;
    }
    // add() in two parts, for a caller that divides two windows' slopes at once: the sums,
    // then the slope numerator() / denominator() handed back by set_slope().
    void accumulate(double tau, double xi, std::size_t i) {
        sum_t_ += tau;
        sum_tt_ += tau * tau;
        sum_x_ += xi;
        sum_tx_ += tau * xi;
        n_ = static_cast<double>(i + 1);
    }
    double numerator() const { return n_ * sum_tx_ - sum_t_ * sum_x_; }
    double denominator() const { return n_ * sum_tt_ - sum_t_ * sum_t_; }
    void set_slope(double slope) { slope_ = slope; }
    // The least-squares line at t_k: intercept_numerator() / count().
    double intercept() const { return intercept_numerator() / n_; }
    double intercept_numerator() const { return sum_x_ - slope_ * sum_t_; }
    double count() const { return n_; }
    double sum_x() const { return sum_x_; }
    double sum_t() const { return sum_t_; }
    // The same within 2 ulps, by a multiplication with 1 / n (computed off the critical path):
    // the slope's and the intercept's divisions in a row were ~20 % of a hull window's time,
    // and the hull test only needs the intercept to within its margin (see above).
    double intercept_near(double inverse_n) const { return intercept_numerator() * inverse_n; }

private:
    double sum_t_ = 0.0, sum_tt_ = 0.0, sum_x_ = 0.0, sum_tx_ = 0.0;
    double n_ = 1.0, slope_ = 0.0;
};

// The plain band test of window i for the least-squares line with the given intercept.
inline bool least_squares_line_passes(const SeriesWindow& w, double slope, double intercept,
                                      std::size_t i, double band) {
    const double x_newest = w.value[0];
    for (std::size_t j = 0; j <= i; ++j) {
        const double residual = (w.value[j] - x_newest) - (intercept - slope * w.dt[j]);
        if (!within_band(residual, band)) return false;
    }
    return true;
}

// The plain O(n^2) reference.
inline WindowChoice bestfit_plain(const SeriesWindow& w, BandTest test, double band) {
    const double x_newest = w.value[0];
    LeastSquaresSums sums;  // sample 0 contributes tau = xi = 0
    WindowChoice choice;
    for (std::size_t i = 1; i <= w.intervals; ++i) {
        const double slope = sums.add(-w.dt[i], w.value[i] - x_newest, i);
        if (i >= 2) {
            const bool passes = test == BandTest::anchored_at_newest
                                    ? anchored_line_passes(w.value, w.dt, slope, i, band)
                                    : least_squares_line_passes(w, slope, sums.intercept(), i, band);
            if (!passes) break;
        }
        choice.slope = slope;
        choice.intervals = static_cast<std::uint32_t>(i);
    }
    return choice;
}

// The hulls the incremental algorithm builds at each sample, and the plainly tested windows'
// lines; kept between calls to reuse their memory.
struct BestFitScratch {
    SupportChain upper;  // points (dt_j, xi_j)
    SupportChain lower;  // points (dt_j, -xi_j)
    // Per plainly tested window i (index i): xi_i = x_{k-i} - x_k, and the line's slope and
    // intercept with the numerators, denominators and sum of tau they are computed from.
    std::vector<double> xi, slope, intercept, numerator, denominator, sum_t;
    // inverse_count[i] = 1 / (i + 1), for the hull windows' intercepts (a division saved per
    // window); grown on demand.
    std::vector<double> inverse_count;
};

// The O(n log n) algorithm: same window, same slope as bestfit_plain for every input. Windows
// up to kPlainWindows are tested plainly (O(i) each is then cheaper than building hulls: on
// noisy data most windows end there); from the next one on, the hulls are built from every
// sample the test covers and grow by one point per window. (Tests pass plain_windows = 1 to
// run the hulls on every window.)
inline constexpr std::size_t kPlainWindows = 16;

// Windows 1..last by the plain test, as bestfit_plain does, with the same expressions for
// every quantity (so the same choice), in three passes: the running sums of every window, then
// all slopes and intercepts four per vector division (independent of one another, so they
// pipeline instead of waiting on the divider window after window), then the band tests in
// order, four residuals per step (band_lanes.hpp). A window after the first failure had its
// line computed for nothing: cheap next to the latency it saves. Returns false at the first
// window that fails (`choice` then holds the last one that passed); otherwise `sums` holds
// window `last` and its slope. Compiled twice, for AVX2 and for the baseline (below).
ESTBENCH_LANES_INLINE bool plain_windows_pass_body(const SeriesWindow& w, BandTest test,
                                                   double band, std::size_t last,
                                                   BestFitScratch& scratch,
                                                   LeastSquaresSums& sums, WindowChoice& choice) {
    const bool anchored = test == BandTest::anchored_at_newest;
    const double x_newest = w.value[0];
    double* xi = scratch.xi.data();
    for (std::size_t j = 0; j <= last; ++j) xi[j] = w.value[j] - x_newest;
    choice.slope = sums.add(-w.dt[1], xi[1], 1);  // window 1 always passes
    choice.intervals = 1;
    if (last < 2) return true;

    LeastSquaresSums running = sums;
    double* numerator = scratch.numerator.data();
    double* denominator = scratch.denominator.data();
    double* intercept = scratch.intercept.data();  // sum_x until the intercepts replace it
    double* sum_t = scratch.sum_t.data();
    for (std::size_t i = 2; i <= last; ++i) {
        running.accumulate(-w.dt[i], xi[i], i);
        numerator[i] = running.numerator();
        denominator[i] = running.denominator();
        intercept[i] = running.sum_x();
        sum_t[i] = running.sum_t();
    }
    double* slope = scratch.slope.data();
    lanes::divide(numerator, denominator, slope, 2, last);
    if (!anchored) {
        // LeastSquaresSums::intercept() of every window: (sum_x - slope sum_t) / n.
        for (std::size_t i = 2; i <= last; ++i) {
            numerator[i] = intercept[i] - slope[i] * sum_t[i];
            denominator[i] = static_cast<double>(i + 1);
        }
        lanes::divide(numerator, denominator, intercept, 2, last);
    }
    for (std::size_t i = 2; i <= last; ++i) {
        const bool passes =
            anchored ? lanes::anchored_residuals_within(w.value, w.dt, slope[i], i, band)
                     : lanes::least_squares_residuals_within(xi, w.dt, slope[i], intercept[i], i,
                                                             band);
        if (!passes) return false;
        choice.slope = slope[i];
        choice.intervals = static_cast<std::uint32_t>(i);
    }
    running.set_slope(slope[last]);
    sums = running;
    return true;
}

#ifdef ESTBENCH_LANES_AVX2
[[gnu::target("avx2"), gnu::noinline]] inline bool plain_windows_pass_avx2(
    const SeriesWindow& w, BandTest test, double band, std::size_t last, BestFitScratch& scratch,
    LeastSquaresSums& sums, WindowChoice& choice) {
    return plain_windows_pass_body(w, test, band, last, scratch, sums, choice);
}
#endif

[[gnu::noinline]] inline bool plain_windows_pass_baseline(const SeriesWindow& w, BandTest test,
                                                          double band, std::size_t last,
                                                          BestFitScratch& scratch,
                                                          LeastSquaresSums& sums,
                                                          WindowChoice& choice) {
    return plain_windows_pass_body(w, test, band, last, scratch, sums, choice);
}

inline bool plain_windows_pass(const SeriesWindow& w, BandTest test, double band,
                               std::size_t last, BestFitScratch& scratch, LeastSquaresSums& sums,
                               WindowChoice& choice) {
    for (std::vector<double>* v : {&scratch.xi, &scratch.slope, &scratch.intercept,
                                   &scratch.numerator, &scratch.denominator, &scratch.sum_t})
        if (v->size() < last + 1) v->resize(last + 1);
#ifdef ESTBENCH_LANES_AVX2
    if (lanes::use_avx2())
        return plain_windows_pass_avx2(w, test, band, last, scratch, sums, choice);
#endif
    return plain_windows_pass_baseline(w, test, band, last, scratch, sums, choice);
}

// Bounds on the extremes max_j / min_j (xi_j + b dt_j) over the samples a window's test covers,
// carried from one window to the next without a hull query (see "Running bounds" above).
struct RunningBounds {
    // 8 u per rounded magnitude: each step rounds a handful of times and the sum of these terms
    // rounds too (relative error far below 2); from the hulls, 8 u per vertex, above their
    // 2 u S each.
    static constexpr double kRounding = 0x1p-50;

    bool known = false;
    double slope = 0.0;         // the window's slope b they hold for
    double upper = 0.0;         // upper + error >= the exact maximum
    double lower = 0.0;         // lower - error <= the exact minimum
    double error = 0.0;

    // Window i's bounds from window i-1's: the samples already covered, whose ages are at most
    // `previous_age_s`, move by (b_i - b_{i-1}) age; `newest` = xi + b_i dt of the one sample
    // the window adds.
    void advance(double slope_i, double previous_age_s, double newest, double newest_age_s) {
        const double shift = (slope_i - slope) * previous_age_s;
        const double raised = upper + std::max(shift, 0.0);
        const double lowered = lower + std::min(shift, 0.0);
        upper = std::max(raised, newest);
        lower = std::min(lowered, newest);
        error += kRounding * (std::fabs(shift) + std::fabs(raised) + std::fabs(lowered) +
                              std::fabs(newest) + std::fabs(slope_i) * newest_age_s);
        slope = slope_i;
    }

    // Window i's bounds from its own samples first..last: each xi_j + b dt_j rounds twice, at
    // magnitudes of at most `scale` (S: Y + |b| dt_i and more).
    void start(const double* value, const double* dt, std::size_t first, std::size_t last,
               double x_newest, double slope_i, double scale) {
        double highest = -std::numeric_limits<double>::infinity();
        double lowest = std::numeric_limits<double>::infinity();
        for (std::size_t j = first; j <= last; ++j) {
            const double v = (value[j] - x_newest) + slope_i * dt[j];
            highest = std::max(highest, v);
            lowest = std::min(lowest, v);
        }
        reset(slope_i, highest, lowest, kRounding * scale);
    }

    // From the hulls' answers for window i (within 2 u S per vertex of the exact extremes).
    void reset(double slope_i, double highest_value, double lowest_value, double query_error) {
        known = true;
        slope = slope_i;
        upper = highest_value;
        lower = lowest_value;
        error = query_error;
    }
};

// bestfit_incremental for one band test (a compile-time constant: fewer live values and no
// test of it in the window loop).
template <BandTest test>
WindowChoice bestfit_incremental_for(const SeriesWindow& w, double band, BestFitScratch& scratch,
                                     std::size_t plain_windows) {
    // 2^-40 = 8192 u: the relative margin per window sample. The floor covers subnormals.
    constexpr double kMarginScale = 0x1p-40;
    constexpr double kMarginFloor = 1e-300;
    constexpr bool anchored = test == BandTest::anchored_at_newest;
    const double x_newest = w.value[0];
    const double position_scale = anchored ? 2.0 * std::fabs(x_newest) : 0.0;
    LeastSquaresSums sums;
    WindowChoice choice;
    const std::size_t plain_last = std::min(w.intervals, std::max<std::size_t>(plain_windows, 1));
    if (!plain_windows_pass(w, test, band, plain_last, scratch, sums, choice)) return choice;
    if (plain_last == w.intervals) return choice;
    scratch.upper.clear();
    scratch.lower.clear();
    scratch.upper.reserve(w.intervals + 1);
    scratch.lower.reserve(w.intervals + 1);
    std::vector<double>& inverse_count = scratch.inverse_count;
    for (std::size_t i = inverse_count.size(); i <= w.intervals; ++i)
        inverse_count.push_back(1.0 / static_cast<double>(i + 1));
    std::size_t next_point = anchored ? 1 : 0;  // the next sample j to add to the hulls
    // Window i tests the samples j = 0..i, or 1..i-1; Y = max |xi_j| over them, one more
    // sample per window.
    double spread = 0.0;
    for (std::size_t j = next_point; j < (anchored ? plain_last : plain_last + 1); ++j)
        spread = std::max(spread, std::fabs(w.value[j] - x_newest));
    RunningBounds bounds;
    for (std::size_t i = plain_last + 1; i <= w.intervals; ++i) {  // i >= 2
        const double slope = sums.add(-w.dt[i], w.value[i] - x_newest, i);
        // The hulls decide with an intercept within 2 ulps of the plain test's (2 u |a_i|,
        // inside the margin's share for |a_i|); a near-tie gets the exact one.
        const double intercept = anchored ? 0.0 : sums.intercept_near(inverse_count[i]);
        const std::size_t newest_tested = anchored ? i - 1 : i;
        spread = std::max(spread, std::fabs(w.value[newest_tested] - x_newest));
        const double scale = position_scale + (anchored ? 2.0 : 1.0) * spread +
                             std::fabs(intercept) + std::fabs(slope) * w.dt[i] + band;
        const double margin = kMarginScale * static_cast<double>(i + 4) * scale + kMarginFloor;
        if (bounds.known)
            bounds.advance(slope, w.dt[newest_tested - 1],
                           (w.value[newest_tested] - x_newest) + slope * w.dt[newest_tested],
                           w.dt[newest_tested]);
        else
            bounds.start(w.value, w.dt, anchored ? 1 : 0, newest_tested, x_newest, slope, scale);
        if (bounds.upper - intercept + bounds.error <= band - margin &&
            bounds.lower - intercept - bounds.error >= -band + margin) {
            ++choice.bound_passes;
            choice.slope = slope;
            choice.intervals = static_cast<std::uint32_t>(i);
            continue;
        }
        // The hulls hold every sample up to the newest tested (added only when queried).
        for (; next_point <= newest_tested; ++next_point) {
            const double x = w.dt[next_point];
            const double y = w.value[next_point] - x_newest;
            scratch.upper.add(x, y);
            scratch.lower.add(x, -y);
        }
        const double highest_value = scratch.upper.max_value(slope);
        const double lowest_value = -scratch.lower.max_value(-slope);
        const double highest = highest_value - intercept;
        const double lowest = lowest_value - intercept;
        bool passes;
        if (highest <= band - margin && lowest >= -band + margin) {
            passes = true;
        } else if (highest > band + margin || lowest < -band - margin) {
            passes = false;
        } else {  // a near-tie, or not finite: the plain test decides
            ++choice.exact_checks;
            passes = anchored ? anchored_line_passes(w.value, w.dt, slope, i, band)
                              : least_squares_line_passes(w, slope, sums.intercept(), i, band);
        }
        if (!passes) break;
        bounds.reset(slope, highest_value, lowest_value,
                     RunningBounds::kRounding * static_cast<double>(i + 1) * scale);
        choice.slope = slope;
        choice.intervals = static_cast<std::uint32_t>(i);
    }
    return choice;
}

inline WindowChoice bestfit_incremental(const SeriesWindow& w, BandTest test, double band,
                                        BestFitScratch& scratch,
                                        std::size_t plain_windows = kPlainWindows) {
    return test == BandTest::anchored_at_newest
               ? bestfit_incremental_for<BandTest::anchored_at_newest>(w, band, scratch,
                                                                       plain_windows)
               : bestfit_incremental_for<BandTest::least_squares_line>(w, band, scratch,
                                                                       plain_windows);
}

}  // namespace estbench::foaw
