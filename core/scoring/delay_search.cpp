#include "scoring/delay_search.hpp"

#include "scoring/scores.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace estbench {

namespace {

constexpr double not_found = std::numeric_limits<double>::quiet_NaN();

void check_order(int derivative_order) {
    if (derivative_order != 1 && derivative_order != 2)
        throw ScoringError("no delay search for derivative order " +
                           std::to_string(derivative_order) + " (expected 1 or 2)");
}

struct CoarseGrid {
    std::vector<double> taus;
    double step_s = 0.0;
};

CoarseGrid make_grid(const EstimateInstants& instants, const DelaySearchOptions& options) {
    const double range_s = options.max_s - options.min_s;
    double step_s = range_s / static_cast<double>(std::max<std::size_t>(options.coarse_steps, 1));
    if (instants.count >= 2) {
        const double period_s = (instants.at(instants.count - 1) - instants.at(0)) /
                                static_cast<double>(instants.count - 1);
        step_s = std::max(step_s, 0.5 * period_s);
    }
    const auto steps =
        std::max<std::size_t>(static_cast<std::size_t>(std::ceil(range_s / step_s - 1e-9)), 1);
    CoarseGrid grid;
    grid.step_s = range_s / static_cast<double>(steps);
    for (std::size_t g = 0; g < steps; ++g)
        grid.taus.push_back(options.min_s + static_cast<double>(g) * grid.step_s);
    grid.taus.push_back(options.max_s);
    return grid;
}

// Every stride-th instant and estimate.
EstimateInstants thinned(const EstimateInstants& instants, std::size_t stride) {
    EstimateInstants subset = instants;
    subset.count = (instants.count + stride - 1) / stride;
    subset.stride = instants.stride * stride;
    return subset;
}

// The grid point with the least mean squared error of each series, truth linearly
// interpolated between its reports. Estimates outer, shifts inner. The grid's points lie a
// coarse step apart (43 reports at 10 kHz) and consecutive estimates of the subset further, so
// nearly every point's truth rows are a cache miss (60 % of this function's time, one after
// the other): each point's rows are prefetched a few points ahead, so that the misses overlap,
// with the next estimate's locations found one estimate ahead for the last points.
std::vector<double> coarse_minima(const ScoringTruth& truth, const EstimateInstants& subset,
                                  const std::vector<DelaySeries>& series, std::size_t stride,
                                  const CoarseGrid& grid) {
    const std::size_t count = series.size();
    const std::size_t points = grid.taus.size();
    const TruthInterpolator& dense = truth.interpolator();
    std::vector<double> sums(points * count, 0.0);  // [shift][series]
    std::vector<double> estimates(count);
    bool order_used[3] = {false, false, false};
    for (const DelaySeries& s : series) order_used[s.derivative_order] = true;
    const bool uniform = dense.uniform();
    const double inverse_h = 1.0 / dense.report_step_s();
    const double last_interval = static_cast<double>(dense.report_count() - 2);
    const auto locate = [&](double t, std::size_t g) -> TruthLocation {
        if (!uniform) return dense.locate(t - grid.taus[g]);
        // Uniform reports: the location is arithmetic (a coarse pass needs no exact ends).
        const double u = (t - grid.taus[g] - dense.start_s()) * inverse_h;
        const double i = std::clamp(std::floor(u), 0.0, last_interval);
        return {static_cast<std::size_t>(i), std::clamp(u - i, 0.0, 1.0)};
    };
    // Locations of estimate k (current) and k + 1 (next), one per grid point.
    std::vector<TruthLocation> current(points), next(points);
    const auto locate_all = [&](std::size_t k, std::vector<TruthLocation>& out) {
        const double t = subset.at(k);
        for (std::size_t g = 0; g < points; ++g) out[g] = locate(t, g);
    };
    const std::size_t row_bytes = truth.joint_count() * sizeof(double);
    // A point's rows are fetched while the point kPrefetchDistance points before it is summed
    // (about a memory latency ahead); all of an estimate's at once would not fit the level-1
    // cache. Written in the loop: GCC deletes calls to a function that only prefetches.
    constexpr std::size_t kPrefetchDistance = 8;
    if (subset.count > 0) locate_all(0, current);
    for (std::size_t k = 0; k < subset.count; ++k) {
        const bool last = k + 1 == subset.count;
        if (!last) locate_all(k + 1, next);
        for (std::size_t n = 0; n < count; ++n) estimates[n] = series[n].estimates.at(k * stride);
        for (std::size_t g = 0; g < points; ++g) {
            const std::size_t ahead = g + kPrefetchDistance;
            const TruthLocation* fetch = ahead < points ? &current[ahead]
                                         : !last && ahead - points < points ? &next[ahead - points]
                                                                           : nullptr;
            for (int r = 0; r < 3 && fetch != nullptr; ++r) {
                if (!order_used[r]) continue;
                // Both reports of the interval: two rows, at most three cache lines.
                const char* first = reinterpret_cast<const char*>(truth.knots(fetch->interval, r));
                __builtin_prefetch(first);
                __builtin_prefetch(first + 64);
                __builtin_prefetch(first + 2 * row_bytes - 1);
            }
            const TruthLocation& location = current[g];
            double* out = sums.data() + g * count;
            for (std::size_t n = 0; n < count; ++n) {
                const int r = series[n].derivative_order;
                const double x0 = truth.knot(series[n].joint, location.interval, r);
                const double x1 = truth.knot(series[n].joint, location.interval + 1, r);
                const double error = estimates[n] - (x0 + location.s * (x1 - x0));
                out[n] += error * error;
            }
        }
        current.swap(next);
    }
    std::vector<double> best_tau(count, not_found);
    for (std::size_t n = 0; n < count; ++n) {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t g = 0; g < points; ++g)
            if (sums[g * count + n] < best) {
                best = sums[g * count + n];
                best_tau[n] = grid.taus[g];
            }
    }
    return best_tau;
}

// The root of f' for every series at once, one sweep per iteration for all series still
// moving. Each series keeps a bracket that starts as [start - width, start + width] within the
// search range and is narrowed by the sign of f' at each evaluated shift. Until f' has been
// seen with both signs, the step is Gauss-Newton (-f'/f''), which may carry the bracket beyond
// its start (without a curvature, the step goes to the bracket's far end, and if f' keeps its
// sign there the bracket moves on by its width): a walk downhill that ends at a local minimum
// or at the end of the search range.
// Once both signs are known the step is regula falsi on the bracket's ends with the Illinois
// modification (an end kept twice has its f' halved), which converges superlinearly on a smooth
// f' and still closes in on a kink; a step leaving the bracket is replaced by bisection.
struct Refined {
    std::vector<double> tau_s;
    std::vector<double> mean_squared;
    int sweeps = 0;
};

class RootBracket {
public:
    RootBracket() = default;
    RootBracket(double start_s, double width_s, double min_s, double max_s)
        : lo_(std::max(min_s, start_s - width_s)),
          hi_(std::min(max_s, start_s + width_s)),
          width_s_(width_s),
          min_s_(min_s),
          max_s_(max_s) {}

    double width_s() const { return hi_ - lo_; }

    // Takes in f at tau; returns the next shift to evaluate, or NaN when the minimum is at an
    // end of the search range.
    double next(double tau, const ShiftedError& at) {
        const bool rising = at.slope > 0.0;  // the minimum lies below tau
        if (rising) {
            hi_ = tau;
            slope_hi_ = at.slope;
            if (last_side_ == 1 && std::isfinite(slope_lo_)) slope_lo_ *= 0.5;
            last_side_ = 1;
            if (!std::isfinite(slope_lo_) && lo_ >= hi_) {  // reached the far end: move on
                if (hi_ <= min_s_) return not_found;
                lo_ = std::max(min_s_, hi_ - width_s_);
            }
        } else {
            lo_ = tau;
            slope_lo_ = at.slope;
            if (last_side_ == -1 && std::isfinite(slope_hi_)) slope_hi_ *= 0.5;
            last_side_ = -1;
            if (!std::isfinite(slope_hi_) && hi_ <= lo_) {
                if (lo_ >= max_s_) return not_found;
                hi_ = std::min(max_s_, lo_ + width_s_);
            }
        }
        if (std::isfinite(slope_lo_) && std::isfinite(slope_hi_)) {
            const double falsi = lo_ - slope_lo_ * (hi_ - lo_) / (slope_hi_ - slope_lo_);
            return falsi > lo_ && falsi < hi_ ? falsi : 0.5 * (lo_ + hi_);
        }
        // One-sided: the Gauss-Newton step, which may go past the unexplored end (the bracket
        // then reaches that far), or to that end when there is no usable curvature.
        const double newton = at.curvature > 0.0 ? tau - at.slope / at.curvature : not_found;
        if (rising) {
            if (!(newton < hi_)) return lo_;
            lo_ = std::min(lo_, std::max(min_s_, newton));
            return std::max(min_s_, newton);
        }
        if (!(newton > lo_)) return hi_;
        hi_ = std::max(hi_, std::min(max_s_, newton));
        return std::min(max_s_, newton);
    }

private:
    double lo_ = 0.0, hi_ = 0.0;
    double width_s_ = 0.0, min_s_ = 0.0, max_s_ = 0.0;
    double slope_lo_ = not_found, slope_hi_ = not_found;  // f' at the ends, once evaluated
    int last_side_ = 0;                                   // -1: lo moved last, +1: hi moved last
};

Refined refine_together(const ScoringTruth& truth, const EstimateInstants& instants,
                        const std::vector<DelaySeries>& series, std::size_t stride,
                        const std::vector<double>& start_s, double bracket_s,
                        const DelaySearchOptions& options) {
    const std::size_t count = series.size();
    Refined result{std::vector<double>(count, not_found), std::vector<double>(count, not_found), 0};
    std::vector<double> tau(start_s);
    std::vector<RootBracket> brackets(count);
    std::vector<ShiftedError> at(count);
    std::vector<std::size_t> moving;
    for (std::size_t n = 0; n < count; ++n) {
        if (!std::isfinite(start_s[n])) continue;
        brackets[n] = RootBracket(start_s[n], bracket_s, options.min_s, options.max_s);
        moving.push_back(n);
    }
    std::vector<ShiftedSeries> batch;
    std::vector<ShiftedError> evaluated;
    const auto evaluate_moving = [&] {
        batch.clear();
        for (std::size_t n : moving) {
            EstimateValues values = series[n].estimates;
            values.stride *= stride;
            batch.push_back({values, series[n].joint, series[n].derivative_order, tau[n]});
        }
        evaluated.resize(batch.size());
        shifted_errors(truth, instants, batch, true, evaluated);
        ++result.sweeps;
        for (std::size_t i = 0; i < moving.size(); ++i) {
            const std::size_t n = moving[i];
            at[n] = evaluated[i];
            if (std::isnan(result.mean_squared[n]) || at[n].mean_squared < result.mean_squared[n]) {
                result.mean_squared[n] = at[n].mean_squared;
                result.tau_s[n] = tau[n];
            }
        }
    };
    evaluate_moving();
    for (int iteration = 0; iteration < options.max_iterations && !moving.empty(); ++iteration) {
        std::vector<std::size_t> still;
        for (std::size_t n : moving) {
            const ShiftedError& e = at[n];
            if (!(e.slope != 0.0) || std::isnan(e.slope)) continue;  // a minimum, or NaN
            // Converged when the best a step can still gain, f'^2 / 2f'', is a negligible part
            // of f: below it f' is as much the truth's rounding as the estimate's error.
            if (e.curvature > 0.0 && e.slope * e.slope / (2.0 * e.curvature) <=
                                         options.relative_tolerance * e.mean_squared)
                continue;
            const double next = brackets[n].next(tau[n], e);
            if (!std::isfinite(next)) continue;  // the minimum is at an end of the range
            if (std::abs(next - tau[n]) <= options.tolerance_s) continue;
            if (brackets[n].width_s() <= options.tolerance_s) continue;
            tau[n] = next;
            still.push_back(n);
        }
        moving.swap(still);
        if (!moving.empty()) evaluate_moving();
    }
    return result;
}

}  // namespace

std::vector<DelayEstimate> find_delays(const ScoringTruth& truth, const EstimateInstants& instants,
                                       const std::vector<DelaySeries>& series,
                                       const DelaySearchOptions& options) {
    if (!(std::isfinite(options.min_s) && std::isfinite(options.max_s) &&
          options.min_s <= options.max_s))
        throw ScoringError("delay search range [" + std::to_string(options.min_s) + ", " +
                           std::to_string(options.max_s) +
                           "] s: expected finite bounds with min <= max");
    for (const auto& s : series) check_order(s.derivative_order);
    std::vector<DelayEstimate> results(series.size());
    if (instants.count == 0 || series.empty()) return results;

    if (options.max_s == options.min_s) {  // an empty range: the delay is its one value
        std::vector<ShiftedSeries> batch;
        for (const auto& s : series)
            batch.push_back({s.estimates, s.joint, s.derivative_order, options.min_s});
        std::vector<ShiftedError> errors(series.size());
        shifted_errors(truth, instants, batch, false, errors);
        for (std::size_t n = 0; n < series.size(); ++n)
            results[n] = {std::isnan(errors[n].mean_squared) ? not_found : options.min_s,
                          std::sqrt(errors[n].mean_squared), 1};
        return results;
    }

    const CoarseGrid grid = make_grid(instants, options);
    const std::size_t stride =
        (instants.count + std::max<std::size_t>(options.coarse_samples, 1) - 1) /
        std::max<std::size_t>(options.coarse_samples, 1);
    const EstimateInstants subset = thinned(instants, stride);
    const std::vector<double> coarse = coarse_minima(truth, subset, series, stride, grid);
    // A subset of half or a third of the estimates saves less than its own sweeps cost.
    // Brackets of two coarse steps either side; they move on when the minimum lies beyond.
    const double bracket_s = 2.0 * grid.step_s;
    const Refined on_subset =
        stride >= 4 ? refine_together(truth, subset, series, stride, coarse, bracket_s, options)
                    : Refined{coarse, {}, 0};
    const Refined on_all =
        refine_together(truth, instants, series, 1, on_subset.tau_s, bracket_s, options);
    for (std::size_t n = 0; n < series.size(); ++n) {
        const double mean_squared = on_all.mean_squared[n];  // NaN if an estimate is NaN
        results[n] = {std::isnan(mean_squared) ? not_found : on_all.tau_s[n],
                      std::sqrt(mean_squared), on_all.sweeps};
    }
    return results;
}

}  // namespace estbench
