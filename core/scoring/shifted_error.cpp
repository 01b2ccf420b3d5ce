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

// Two estimates of one series at a time, in the two lanes of a vector (GCC/Clang vector
// extensions: SSE2 on x86-64): each lane does the very operations of add() on its own
// estimate, in the same order, so every lane's value is add()'s to the bit; the sums then
// take lane 0 before lane 1, the order add() would. Half the arithmetic instructions of two
// add() calls; the grid's weights are one set per series.
using Lanes = double __attribute__((vector_size(16)));

Lanes apply(const HermiteWeights& w, const IntervalData& d0, const IntervalData& d1) {
    const Lanes q{d0.q, d1.q}, q_difference{d0.q_difference, d1.q_difference};
    const Lanes v0{d0.v0, d1.v0}, a0{d0.a0, d1.a0}, v1{d0.v1, d1.v1}, a1{d0.a1, d1.a1};
    return w.base * q + w.q_difference * q_difference + w.velocity_start * v0 +
           w.acceleration_start * a0 + w.velocity_end * v1 + w.acceleration_end * a1;
}

template <bool WithDerivatives>
[[gnu::always_inline]] inline void add_two(Sums& sums, double estimate0, double estimate1,
                                           const IntervalData& d0, const IntervalData& d1,
                                           const HermiteWeights& w0, const HermiteWeights& w1) {
    const Lanes error = Lanes{estimate0, estimate1} - apply(w0, d0, d1);
    const Lanes squared = error * error;
    if constexpr (WithDerivatives) {
        const Lanes rate = apply(w1, d0, d1);
        const Lanes slope = error * rate, curvature = rate * rate;
        sums.squared += squared[0];
        sums.slope += slope[0];
        sums.curvature += curvature[0];
        sums.squared += squared[1];
        sums.slope += slope[1];
        sums.curvature += curvature[1];
    } else {
        sums.squared += squared[0];
        sums.squared += squared[1];
    }
}

// Any instant: locate it and build its own weights. Sums by value: a sweep's sums then stay
// in registers (a reference to them, passed to this out-of-line call, kept them in memory).
template <bool WithDerivatives>
Sums add_located(Sums sums, const ScoringTruth& truth, double t_s, double estimate,
                 std::size_t joint, int r) {
    const TruthLocation location = truth.interpolator().locate(t_s);
    const double h = truth.interpolator().interval_step_s(location.interval);
    const IntervalData data = truth.interval(joint, location.interval);
    const HermiteWeights w0 = hermite_weights(location.s, h, r);
    if constexpr (WithDerivatives)
        add<true>(sums, estimate, data, w0, hermite_weights(location.s, h, r + 1));
    else
        add<false>(sums, estimate, data, w0, w0);
    return sums;
}

// A shift on a uniform grid: t - tau = t_(i + m) + s h for every report time t_i.
struct GridShift {
    std::int64_t m = 0;
    double s = 0.0;
    HermiteWeights w0, w1;
};

// The sweeps go over the estimates in blocks of kBlock and, within a block, one series at a
// time: each series then reads its truth rows as one forward stream (which the hardware
// prefetches), where a sample-by-sample pass over all series interleaves 3 streams per series
// (12 series: 36) and stalls on nearly every truth load. Every series still sums its samples
// in the same order, so the sums are the same to the bit.
constexpr std::size_t kBlock = 256;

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
    double times[kBlock];
    for (std::size_t k0 = 0; k0 < instants.count; k0 += kBlock) {
        const std::size_t k1 = std::min(instants.count, k0 + kBlock);
        for (std::size_t k = k0; k < k1; ++k) times[k - k0] = instants.at(k) - start_s;
        for (std::size_t n = 0; n < series.size(); ++n) {
            const ShiftedSeries& one = series[n];
            const int r = one.derivative_order;
            Sums own = sums[n];
            for (std::size_t k = k0; k < k1; ++k) {
                const double u = (times[k - k0] - one.tau_s) * inverse_h;
                const double interval = std::clamp(std::floor(u), 0.0, last_interval);
                const double s = std::clamp(u - interval, 0.0, 1.0);
                const HermiteWeights w0 = hermite_weights(hermite_basis(s, r), scales0[n]);
                const HermiteWeights w1 =
                    WithDerivatives ? hermite_weights(hermite_basis(s, r + 1), scales1[n]) : w0;
                add<WithDerivatives>(own, one.estimates.at(k),
                                     truth.interval(one.joint, static_cast<std::size_t>(interval)),
                                     w0, w1);
            }
            sums[n] = own;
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
                sums[n] = add_located<WithDerivatives>(sums[n], truth, t - series[n].tau_s,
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
    std::int64_t reports[kBlock];
    for (std::size_t k0 = 0; k0 < instants.count; k0 += kBlock) {
        const std::size_t k1 = std::min(instants.count, k0 + kBlock);
        for (std::size_t k = k0; k < k1; ++k)
            // On the grid, within 1e-6 steps of a whole number >= 0: truncating x + 0.5 is
            // llround's answer without its library call.
            reports[k - k0] = static_cast<std::int64_t>((instants.at(k) - start_s) * inverse_h + 0.5);
        for (std::size_t n = 0; n < series.size(); ++n) {
            const ShiftedSeries& one = series[n];
            const GridShift& shift = shifts[n];
            Sums own = sums[n];
            std::size_t k = k0;
            for (; k + 1 < k1; k += 2) {  // pairs inside the truth's intervals
                const std::int64_t i0 = reports[k - k0] + shift.m, i1 = reports[k + 1 - k0] + shift.m;
                if (!(i0 >= 0 && i1 <= last_interval)) break;  // reports increase: i0 < i1
                add_two<WithDerivatives>(own, one.estimates.at(k), one.estimates.at(k + 1),
                                         truth.interval(one.joint, static_cast<std::size_t>(i0)),
                                         truth.interval(one.joint, static_cast<std::size_t>(i1)),
                                         shift.w0, shift.w1);
            }
            for (; k < k1; ++k) {  // the rest of the block (its ends, or near the truth's ends)
                const std::int64_t i = reports[k - k0] + shift.m;
                if (i >= 0 && i <= last_interval) {
                    add<WithDerivatives>(own, one.estimates.at(k),
                                         truth.interval(one.joint, static_cast<std::size_t>(i)),
                                         shift.w0, shift.w1);
                } else {
                    // The last report itself (s == 0 one past the last interval), or a time the
                    // caller let fall just outside: the general path clamps and checks.
                    own = add_located<WithDerivatives>(own, truth, instants.at(k) - one.tau_s,
                                                       one.estimates.at(k), one.joint,
                                                       one.derivative_order);
                }
            }
            sums[n] = own;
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
