#include "scoring/shifted_error.hpp"

#include "scoring/vector_isa.hpp"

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

// Four estimates of one series at a time, in the lanes of a 32-byte vector (GCC/Clang vector
// extensions): one AVX register where the CPU has AVX2 (grid_quads), two SSE2 halves
// otherwise. Each lane does the very operations of add() on its own estimate, in the same
// order (no fused multiply-adds: -ffp-contract=off, and the AVX2 code is compiled without
// FMA), so every lane's value is add()'s to the bit; the sums then take lanes 0, 1, 2, 3 in
// turn, the order add() would. The weights are one set per series, broadcast once per sweep.
using Lanes = double __attribute__((vector_size(32)));
// Functions taking or returning Lanes are inlined into their callers (always_inline), so the
// baseline's and AVX's different ways of passing 32-byte vectors never meet (-Wno-psabi).

struct LaneWeights {
    Lanes base, q_difference, velocity_start, acceleration_start, velocity_end, acceleration_end;
};

LaneWeights broadcast(const HermiteWeights& w) {
    const auto splat = [](double x) { return Lanes{x, x, x, x}; };
    return {splat(w.base),           splat(w.q_difference), splat(w.velocity_start),
            splat(w.acceleration_start), splat(w.velocity_end), splat(w.acceleration_end)};
}

// Four intervals' data, one interval per lane.
struct IntervalLanes {
    Lanes q, q_difference, v0, a0, v1, a1;
};

[[gnu::always_inline]] inline Lanes load_lanes(const double* p) {
    Lanes v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// Intervals i .. i + 3 (consecutive estimates on consecutive reports): six vector loads; the
// q differences are the very subtractions ScoringTruth::interval() does, four at a time.
[[gnu::always_inline]] inline IntervalLanes adjacent_intervals(const double* q, const double* qd,
                                                               const double* qdd, std::size_t i) {
    const Lanes q0 = load_lanes(q + i);
    return {q0, load_lanes(q + i + 1) - q0, load_lanes(qd + i), load_lanes(qdd + i),
            load_lanes(qd + i + 1), load_lanes(qdd + i + 1)};
}

// p[i[l] + offset] in lane l.
[[gnu::always_inline]] inline Lanes gather(const double* p, const std::size_t* i,
                                           std::size_t offset) {
    return Lanes{p[i[0] + offset], p[i[1] + offset], p[i[2] + offset], p[i[3] + offset]};
}

// Any four intervals i[0..3].
[[gnu::always_inline]] inline IntervalLanes gathered_intervals(const double* q, const double* qd,
                                                               const double* qdd,
                                                               const std::size_t* i) {
    const Lanes q0 = gather(q, i, 0);
    return {q0,
            gather(q, i, 1) - q0,
            gather(qd, i, 0),
            gather(qdd, i, 0),
            gather(qd, i, 1),
            gather(qdd, i, 1)};
}

// IntervalData::apply's operations, in its order, in every lane.
[[gnu::always_inline]] inline Lanes apply(const LaneWeights& w, const IntervalLanes& d) {
    return w.base * d.q + w.q_difference * d.q_difference + w.velocity_start * d.v0 +
           w.acceleration_start * d.a0 + w.velocity_end * d.v1 + w.acceleration_end * d.a1;
}

// One series over a block's estimates, four at a time while all four lie inside the truth's
// intervals; returns how many estimates it summed (the caller does the rest one by one).
struct GridRun {
    const double* q;
    const double* qd;
    const double* qdd;
    const std::int64_t* reports;  // the block's report indices
    std::size_t count;            // estimates in the block
    std::int64_t shift;           // m: whole report steps of the shift
    std::int64_t last_interval;
    const double* estimates;      // the block's first estimate
    std::size_t stride;
    const LaneWeights* w0;
    const LaneWeights* w1;
    // Whether the block's reports lie far apart (a thinned subset, or a low sampling rate):
    // each estimate's truth is then a cache miss the hardware does not foresee, so it is
    // fetched kSparseLead estimates ahead.
    bool sparse;
};

constexpr std::size_t kSparseLead = 8;

template <bool WithDerivatives>
[[gnu::always_inline]] inline std::size_t grid_quads_body(Sums& sums, const GridRun& run) {
    Sums own = sums;
    std::size_t k = 0;
    for (; k + 3 < run.count; k += 4) {
        std::int64_t i[4];
        for (int l = 0; l < 4; ++l) i[l] = run.reports[k + l] + run.shift;
        if (!(i[0] >= 0 && i[3] <= run.last_interval)) break;  // reports increase
        if (run.sparse && k + kSparseLead + 3 < run.count)
            for (std::size_t l = k + kSparseLead; l < k + kSparseLead + 4; ++l) {
                const std::int64_t ahead = run.reports[l] + run.shift;
                if (ahead < 0 || ahead > run.last_interval) continue;
                // Each column's two reports: one cache line, or two.
                for (const double* column : {run.q, run.qd, run.qdd}) {
                    __builtin_prefetch(column + ahead);
                    __builtin_prefetch(column + ahead + 1);
                }
            }
        const std::size_t at[4] = {static_cast<std::size_t>(i[0]), static_cast<std::size_t>(i[1]),
                                   static_cast<std::size_t>(i[2]), static_cast<std::size_t>(i[3])};
        const IntervalLanes data = i[3] == i[0] + 3
                                       ? adjacent_intervals(run.q, run.qd, run.qdd, at[0])
                                       : gathered_intervals(run.q, run.qd, run.qdd, at);
        const double* e = run.estimates + k * run.stride;
        const Lanes estimate{e[0], e[run.stride], e[2 * run.stride], e[3 * run.stride]};
        const Lanes error = estimate - apply(*run.w0, data);
        const Lanes squared = error * error;
        if constexpr (WithDerivatives) {
            const Lanes rate = apply(*run.w1, data);
            const Lanes slope = error * rate, curvature = rate * rate;
            for (int l = 0; l < 4; ++l) {
                own.squared += squared[l];
                own.slope += slope[l];
                own.curvature += curvature[l];
            }
        } else {
            for (int l = 0; l < 4; ++l) own.squared += squared[l];
        }
    }
    sums = own;
    return k;
}

// The same code for AVX2 and for the x86-64 baseline (scoring/vector_isa.hpp).
#ifdef ESTBENCH_SCORING_AVX2
template <bool WithDerivatives>
__attribute__((target("avx2"), noinline)) std::size_t grid_quads_avx2(Sums& sums, const GridRun& run) {
    return grid_quads_body<WithDerivatives>(sums, run);
}
#endif

template <bool WithDerivatives>
__attribute__((noinline)) std::size_t grid_quads_baseline(Sums& sums, const GridRun& run) {
    return grid_quads_body<WithDerivatives>(sums, run);
}

template <bool WithDerivatives>
std::size_t grid_quads(Sums& sums, const GridRun& run) {
#ifdef ESTBENCH_SCORING_AVX2
    if (use_avx2()) return grid_quads_avx2<WithDerivatives>(sums, run);
#endif
    return grid_quads_baseline<WithDerivatives>(sums, run);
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
    LaneWeights lanes0, lanes1;  // w0 and w1 in every lane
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
        shift.lanes0 = broadcast(shift.w0);
        shift.lanes1 = broadcast(shift.w1);
    }
    const auto last_interval = static_cast<std::int64_t>(dense.report_count()) - 2;
    std::int64_t reports[kBlock];
    for (std::size_t k0 = 0; k0 < instants.count; k0 += kBlock) {
        const std::size_t k1 = std::min(instants.count, k0 + kBlock);
        for (std::size_t k = k0; k < k1; ++k)
            reports[k - k0] = static_cast<std::int64_t>(dense.grid_report(instants.at(k)));
        // Far apart: more than two reports per estimate on average.
        const bool sparse = reports[k1 - k0 - 1] - reports[0] > 2 * static_cast<std::int64_t>(k1 - k0);
        for (std::size_t n = 0; n < series.size(); ++n) {
            const ShiftedSeries& one = series[n];
            const GridShift& shift = shifts[n];
            const GridRun run{truth.column(one.joint, 0),
                              truth.column(one.joint, 1),
                              truth.column(one.joint, 2),
                              reports,
                              k1 - k0,
                              shift.m,
                              last_interval,
                              one.estimates.values + k0 * one.estimates.stride,
                              one.estimates.stride,
                              &shift.lanes0,
                              &shift.lanes1,
                              sparse};
            Sums own = sums[n];
            std::size_t k = k0 + grid_quads<WithDerivatives>(own, run);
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
