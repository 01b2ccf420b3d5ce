#include "scoring/shifted_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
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

// A series' weights, each in both lanes (broadcast once per sweep rather than per pair).
struct LaneWeights {
    Lanes base, q_difference, velocity_start, acceleration_start, velocity_end, acceleration_end;
    explicit LaneWeights(const HermiteWeights& w)
        : base{w.base, w.base},
          q_difference{w.q_difference, w.q_difference},
          velocity_start{w.velocity_start, w.velocity_start},
          acceleration_start{w.acceleration_start, w.acceleration_start},
          velocity_end{w.velocity_end, w.velocity_end},
          acceleration_end{w.acceleration_end, w.acceleration_end} {}
};

// Two intervals' data, one interval per lane.
struct IntervalPair {
    Lanes q, q_difference, v0, a0, v1, a1;
};

// Intervals i0 and i1 of a joint from its columns.
IntervalPair interval_pair(const double* q, const double* qd, const double* qdd, std::size_t i0,
                           std::size_t i1) {
    return {Lanes{q[i0], q[i1]},           Lanes{q[i0 + 1] - q[i0], q[i1 + 1] - q[i1]},
            Lanes{qd[i0], qd[i1]},         Lanes{qdd[i0], qdd[i1]},
            Lanes{qd[i0 + 1], qd[i1 + 1]}, Lanes{qdd[i0 + 1], qdd[i1 + 1]}};
}

Lanes load_two(const double* p) {
    Lanes v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// Intervals i and i + 1 (consecutive estimates on consecutive reports): six vector loads. The
// q differences are the very subtractions interval_pair() does, two at a time.
IntervalPair adjacent_intervals(const double* q, const double* qd, const double* qdd,
                                std::size_t i) {
    const Lanes q0 = load_two(q + i);
    return {q0, load_two(q + i + 1) - q0, load_two(qd + i), load_two(qdd + i),
            load_two(qd + i + 1), load_two(qdd + i + 1)};
}

// IntervalData::apply's operations, in its order, in both lanes.
Lanes apply(const LaneWeights& w, const IntervalPair& d) {
    return w.base * d.q + w.q_difference * d.q_difference + w.velocity_start * d.v0 +
           w.acceleration_start * d.a0 + w.velocity_end * d.v1 + w.acceleration_end * d.a1;
}

template <bool WithDerivatives>
[[gnu::always_inline]] inline void add_two(Sums& sums, Lanes estimates, const IntervalPair& d,
                                           const LaneWeights& w0, const LaneWeights& w1) {
    const Lanes error = estimates - apply(w0, d);
    const Lanes squared = error * error;
    if constexpr (WithDerivatives) {
        const Lanes rate = apply(w1, d);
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
    std::vector<LaneWeights> lane_w0, lane_w1;
    for (const GridShift& shift : shifts) {
        lane_w0.emplace_back(shift.w0);
        lane_w1.emplace_back(shift.w1);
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
            const LaneWeights& w0 = lane_w0[n];
            const LaneWeights& w1 = lane_w1[n];
            const double* q = truth.column(one.joint, 0);
            const double* qd = truth.column(one.joint, 1);
            const double* qdd = truth.column(one.joint, 2);
            Sums own = sums[n];
            std::size_t k = k0;
            for (; k + 1 < k1; k += 2) {  // pairs inside the truth's intervals
                const std::int64_t i0 = reports[k - k0] + shift.m, i1 = reports[k + 1 - k0] + shift.m;
                if (!(i0 >= 0 && i1 <= last_interval)) break;  // reports increase: i0 < i1
                const auto first = static_cast<std::size_t>(i0);
                const IntervalPair data =
                    i1 == i0 + 1 ? adjacent_intervals(q, qd, qdd, first)
                                 : interval_pair(q, qd, qdd, first, static_cast<std::size_t>(i1));
                add_two<WithDerivatives>(own, Lanes{one.estimates.at(k), one.estimates.at(k + 1)},
                                         data, w0, w1);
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
