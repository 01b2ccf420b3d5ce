#include "scoring/delay_search.hpp"

#include "scoring/scores.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace estbench {

namespace {

const JointMatrix& knot_values(const TruthInterpolator& truth, int derivative_order) {
    switch (derivative_order) {
    case 0: return truth.truth().position_rad;
    case 1: return truth.truth().velocity_rad_s;
    case 2: return truth.truth().acceleration_rad_s2;
    default:
        throw ScoringError("no truth quantity of derivative order " +
                           std::to_string(derivative_order));
    }
}

struct CoarseGrid {
    double start_s = 0.0;
    double step_s = 0.0;
    std::size_t steps = 0;  // points: steps + 1
    double at(std::size_t i) const { return start_s + static_cast<double>(i) * step_s; }
};

CoarseGrid make_grid(const EstimateInstants& instants, const DelaySearchOptions& options) {
    const double range_s = options.max_s - options.min_s;
    CoarseGrid grid{options.min_s, 0.0, 0};
    if (range_s <= 0.0) return grid;
    double step_s = range_s / static_cast<double>(std::max<std::size_t>(options.coarse_steps, 1));
    if (instants.count >= 2) {
        const double period_s = (instants.time_s[instants.count - 1] - instants.time_s[0]) /
                                static_cast<double>(instants.count - 1);
        step_s = std::max(step_s, 0.5 * period_s);
    }
    grid.steps = static_cast<std::size_t>(std::ceil(range_s / step_s - 1e-9));
    grid.steps = std::max<std::size_t>(grid.steps, 1);
    grid.step_s = range_s / static_cast<double>(grid.steps);
    return grid;
}

// Coarse minimum of each series: the grid point with the least mean squared error on an evenly
// spaced subset of the estimates, truth linearly interpolated between its reports.
std::vector<double> coarse_minima(const TruthInterpolator& truth, const EstimateInstants& instants,
                                  const std::vector<DelaySeries>& series, const CoarseGrid& grid,
                                  const DelaySearchOptions& options) {
    const std::size_t subset = std::min(instants.count, std::max<std::size_t>(options.coarse_samples, 1));
    std::vector<std::size_t> picked(subset);
    for (std::size_t i = 0; i < subset; ++i)
        picked[i] = static_cast<std::size_t>((static_cast<unsigned long long>(i) * instants.count) /
                                             subset);
    std::vector<const JointMatrix*> knots;
    for (const auto& s : series) knots.push_back(&knot_values(truth, s.derivative_order));
    const std::size_t joints = truth.joint_count();

    std::vector<double> best_tau(series.size(), grid.at(0));
    std::vector<double> best_error(series.size(), std::numeric_limits<double>::infinity());
    std::vector<double> sums(series.size());
    for (std::size_t g = 0; g <= grid.steps; ++g) {
        const double tau_s = g == grid.steps ? options.max_s : grid.at(g);
        std::fill(sums.begin(), sums.end(), 0.0);
        for (std::size_t k : picked) {
            const TruthLocation location = truth.locate(instants.time_s[k] - tau_s);
            const std::size_t a = location.interval * joints;
            for (std::size_t n = 0; n < series.size(); ++n) {
                const double* x = knots[n]->data.data() + a + series[n].joint;
                const double value = x[0] + location.s * (x[joints] - x[0]);
                const double error = series[n].estimates.at(k) - value;
                sums[n] += error * error;
            }
        }
        for (std::size_t n = 0; n < series.size(); ++n)
            if (sums[n] < best_error[n]) {
                best_error[n] = sums[n];
                best_tau[n] = tau_s;
            }
    }
    for (std::size_t n = 0; n < series.size(); ++n)
        if (!std::isfinite(best_error[n])) best_tau[n] = std::numeric_limits<double>::quiet_NaN();
    return best_tau;
}

DelayEstimate refine(const TruthInterpolator& truth, const EstimateInstants& instants,
                     const DelaySeries& series, double coarse_tau_s, double bracket_s,
                     const DelaySearchOptions& options) {
    DelayEstimate result;
    double lo = std::max(options.min_s, coarse_tau_s - bracket_s);
    double hi = std::min(options.max_s, coarse_tau_s + bracket_s);
    double tau = coarse_tau_s;
    const auto evaluate = [&](double t) {
        ++result.refine_passes;
        return shifted_error(truth, instants, series.estimates, series.joint,
                             series.derivative_order, t, true);
    };
    ShiftedError at = evaluate(tau);
    double best_tau = tau, best_error = at.mean_squared;
    for (int iteration = 0; iteration < options.max_iterations; ++iteration) {
        if (at.slope > 0.0) hi = tau;
        else if (at.slope < 0.0) lo = tau;
        else break;  // f' = 0: a minimum (or NaN: nothing to refine)
        double next = at.curvature > 0.0 ? tau - at.slope / at.curvature
                                         : std::numeric_limits<double>::quiet_NaN();
        if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
        if (std::abs(next - tau) <= options.tolerance_s) break;
        tau = next;
        at = evaluate(tau);
        if (at.mean_squared < best_error) {
            best_error = at.mean_squared;
            best_tau = tau;
        }
        if (hi - lo <= options.tolerance_s) break;
    }
    result.delay_s = best_tau;
    result.jitter = std::sqrt(best_error);
    return result;
}

}  // namespace

std::vector<DelayEstimate> find_delays(const TruthInterpolator& truth,
                                       const EstimateInstants& instants,
                                       const std::vector<DelaySeries>& series,
                                       const DelaySearchOptions& options) {
    if (!(std::isfinite(options.min_s) && std::isfinite(options.max_s) &&
          options.min_s <= options.max_s))
        throw ScoringError("delay search range [" + std::to_string(options.min_s) + ", " +
                           std::to_string(options.max_s) +
                           "] s: expected finite bounds with min <= max");
    std::vector<DelayEstimate> results(series.size());
    if (instants.count == 0 || series.empty()) return results;
    const CoarseGrid grid = make_grid(instants, options);
    if (grid.steps == 0) {  // an empty range: the delay is its one value
        for (std::size_t n = 0; n < series.size(); ++n) {
            const ShiftedError e = shifted_error(truth, instants, series[n].estimates,
                                                 series[n].joint, series[n].derivative_order,
                                                 options.min_s, false);
            results[n] = {options.min_s, std::sqrt(e.mean_squared), 1};
        }
        return results;
    }
    const std::vector<double> coarse = coarse_minima(truth, instants, series, grid, options);
    for (std::size_t n = 0; n < series.size(); ++n)
        if (std::isfinite(coarse[n]))
            results[n] = refine(truth, instants, series[n], coarse[n], grid.step_s, options);
    return results;
}

}  // namespace estbench
