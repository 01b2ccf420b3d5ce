#include "scoring/shifted_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace estbench {

namespace {

struct Sums {
    double squared = 0.0;
    double slope = 0.0;
    double curvature = 0.0;
};

// Inlined by force: it is the inner loop's body, and GCC 12 keeps it a call otherwise.
template <bool WithDerivatives>
[[gnu::always_inline]] inline void add(Sums& sums, double estimate, const IntervalData& data,
                                       const HermiteWeights& w0, const HermiteWeights& w1) {
    const double error = estimate - data.apply(w0);
    sums.squared += error * error;
    if constexpr (WithDerivatives) {
        const double rate = data.apply(w1);
        sums.slope += error * rate;
        sums.curvature += rate * rate;
    }
}

// Any instant: locate it and build its own weights.
template <bool WithDerivatives>
void add_located(Sums& sums, const ScoringTruth& truth, double t_s, double estimate,
                 std::size_t joint, int r) {
    const TruthLocation location = truth.interpolator().locate(t_s);
    const double h = truth.interpolator().interval_step_s(location.interval);
    const IntervalData data = truth.interval(joint, location.interval);
    const HermiteWeights w0 = hermite_weights(location.s, h, r);
    if constexpr (WithDerivatives)
        add<true>(sums, estimate, data, w0, hermite_weights(location.s, h, r + 1));
    else
        add<false>(sums, estimate, data, w0, w0);
}

// A shift on a uniform grid: t - tau = t_(i + m) + s h for every report time t_i.
struct GridShift {
    std::int64_t m = 0;
    double s = 0.0;
    HermiteWeights w0, w1;
};

// Instants between the reports of a uniform truth: the location is arithmetic and the step
// powers are the same for every sample; only the basis depends on the sample.
template <bool WithDerivatives>
void sweep_between_reports(const ScoringTruth& truth, const EstimateInstants& instants,
                           std::span<const ShiftedSeries> series, std::vector<Sums>& sums) {
    const TruthInterpolator& dense = truth.interpolator();
    const double h = dense.report_step_s();
    const double inverse_h = 1.0 / h;
    const double start_s = dense.start_s();
    const double last_interval = static_cast<double>(dense.report_count() - 2);
    std::vector<HermiteScales> scales0, scales1;
    for (const ShiftedSeries& s : series) {
        scales0.push_back(hermite_scales(h, s.derivative_order));
        scales1.push_back(hermite_scales(h, s.derivative_order + 1));
    }
    for (std::size_t k = 0; k < instants.count; ++k) {
        const double t = instants.at(k) - start_s;
        for (std::size_t n = 0; n < series.size(); ++n) {
            const double u = (t - series[n].tau_s) * inverse_h;
            const double interval = std::clamp(std::floor(u), 0.0, last_interval);
            const double s = std::clamp(u - interval, 0.0, 1.0);
            const int r = series[n].derivative_order;
            const HermiteWeights w0 = hermite_weights(hermite_basis(s, r), scales0[n]);
            const HermiteWeights w1 =
                WithDerivatives ? hermite_weights(hermite_basis(s, r + 1), scales1[n]) : w0;
            add<WithDerivatives>(
                sums[n], series[n].estimates.at(k),
                truth.interval(series[n].joint, static_cast<std::size_t>(interval)), w0, w1);
        }
    }
}

template <bool WithDerivatives>
void sweep(const ScoringTruth& truth, const EstimateInstants& instants,
           std::span<const ShiftedSeries> series, std::vector<Sums>& sums) {
    const TruthInterpolator& dense = truth.interpolator();
    if (!instants.on_report_grid && dense.uniform()) {
        sweep_between_reports<WithDerivatives>(truth, instants, series, sums);
        return;
    }
    if (!dense.uniform()) {
        for (std::size_t k = 0; k < instants.count; ++k) {
            const double t = instants.at(k);
            for (std::size_t n = 0; n < series.size(); ++n)
                add_located<WithDerivatives>(sums[n], truth, t - series[n].tau_s,
                                             series[n].estimates.at(k), series[n].joint,
                                             series[n].derivative_order);
        }
        return;
    }
    const double h = dense.report_step_s();
    const double inverse_h = 1.0 / h;
    const double start_s = dense.start_s();
    std::vector<GridShift> shifts(series.size());
    for (std::size_t n = 0; n < series.size(); ++n) {
        const double u = -series[n].tau_s / h;
        const double whole = std::floor(u);
        GridShift& shift = shifts[n];
        shift.m = static_cast<std::int64_t>(whole);
        shift.s = u - whole;
        shift.w0 = hermite_weights(shift.s, h, series[n].derivative_order);
        shift.w1 = WithDerivatives ? hermite_weights(shift.s, h, series[n].derivative_order + 1)
                                   : shift.w0;
    }
    const auto last_interval = static_cast<std::int64_t>(dense.report_count()) - 2;
    for (std::size_t k = 0; k < instants.count; ++k) {
        const double t = instants.at(k);
        const std::int64_t report = std::llround((t - start_s) * inverse_h);
        for (std::size_t n = 0; n < series.size(); ++n) {
            const std::int64_t i = report + shifts[n].m;
            if (i >= 0 && i <= last_interval) {
                add<WithDerivatives>(sums[n], series[n].estimates.at(k),
                                     truth.interval(series[n].joint, static_cast<std::size_t>(i)),
                                     shifts[n].w0, shifts[n].w1);
            } else {
                // The last report itself (s == 0 one past the last interval), or a time the
                // caller let fall just outside: the general path clamps and checks.
                add_located<WithDerivatives>(sums[n], truth, t - series[n].tau_s,
                                             series[n].estimates.at(k), series[n].joint,
                                             series[n].derivative_order);
            }
        }
    }
}

}  // namespace

void shifted_errors(const ScoringTruth& truth, const EstimateInstants& instants,
                    std::span<const ShiftedSeries> series, bool with_derivatives,
                    std::span<ShiftedError> out) {
    std::vector<Sums> sums(series.size());
    if (with_derivatives)
        sweep<true>(truth, instants, series, sums);
    else
        sweep<false>(truth, instants, series, sums);
    const double n = static_cast<double>(instants.count);
    for (std::size_t i = 0; i < series.size() && i < out.size(); ++i)
        out[i] = {sums[i].squared / n, 2.0 * sums[i].slope / n, 2.0 * sums[i].curvature / n};
}

ShiftedError shifted_error(const ScoringTruth& truth, const EstimateInstants& instants,
                           const ShiftedSeries& series, bool with_derivatives) {
    ShiftedError result;
    shifted_errors(truth, instants, std::span<const ShiftedSeries>(&series, 1), with_derivatives,
                   std::span<ShiftedError>(&result, 1));
    return result;
}

}  // namespace estbench
