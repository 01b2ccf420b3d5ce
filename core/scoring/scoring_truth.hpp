// A truth series as the scoring reads it: its interpolator, the row-major q, qd, qdd read in
// place, and each joint's rest intervals. No copy: a 15 s, 10 kHz, 6-joint truth is 20 MB,
// whose fresh pages cost more than scoring a 10 kHz estimate on a virtual machine. Built once
// per cell and shared by its runs: the rest intervals scan the whole truth (6% of a matrix's
// CPU when every run did it).
#pragma once

#include "scoring/rest_periods.hpp"
#include "series/truth_interpolation.hpp"

#include <cstddef>
#include <vector>

namespace estbench {

// The six data of one joint on one report interval.
struct IntervalData {
    double q, q_difference, v0, a0, v1, a1;
    double apply(const HermiteWeights& w) const {
        return w.base * q + w.q_difference * q_difference + w.velocity_start * v0 +
               w.acceleration_start * a0 + w.velocity_end * v1 + w.acceleration_end * a1;
    }
};

class ScoringTruth {
public:
    // Keeps a reference: `truth` must outlive this. Throws ScoringError for a truth that
    // cannot be interpolated (fewer than 2 reports, times out of order, sizes that differ).
    // Finds the rest intervals of every joint under `rest`.
    explicit ScoringTruth(const KinematicSeries& truth, const RestSettings& rest = {});

    const TruthInterpolator& interpolator() const { return interpolator_; }
    const KinematicSeries& series() const { return interpolator_.truth(); }
    std::size_t joint_count() const { return interpolator_.joint_count(); }

    // (q, qd, qdd) of `joint` at report i: derivative_order 0, 1, 2.
    double knot(std::size_t joint, std::size_t report, int derivative_order) const {
        return matrix(derivative_order)[report * joints_ + joint];
    }
    IntervalData interval(std::size_t joint, std::size_t interval) const {
        const std::size_t a = interval * joints_ + joint, b = a + joints_;
        return {q_[a], q_[b] - q_[a], qd_[a], qdd_[a], qd_[b], qdd_[b]};
    }

    // The joint's rest intervals under `settings`: those found at construction when the
    // settings are the same, found afresh otherwise.
    std::vector<RestInterval> rest_intervals(std::size_t joint, const RestSettings& settings) const;

private:
    const double* matrix(int derivative_order) const {
        return derivative_order == 0 ? q_ : derivative_order == 1 ? qd_ : qdd_;
    }

    TruthInterpolator interpolator_;
    std::size_t joints_;
    const double* q_;
    const double* qd_;
    const double* qdd_;
    RestSettings rest_settings_;
    std::vector<std::vector<RestInterval>> rest_;  // per joint
};

}  // namespace estbench
