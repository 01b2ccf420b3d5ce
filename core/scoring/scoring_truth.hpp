// A truth series as the scoring reads it: its interpolator, q, qd and qdd copied joint by joint
// (each joint's column contiguous), and each joint's rest intervals. The delay search reads one
// joint at a time along the reports: from the row-major series every cache line it loads held
// all six joints, six times the memory traffic, and a 256-estimate block of 12 series filled
// the 512 KiB L2. The copy is 20 MB for a 15 s, 10 kHz, 6-joint truth, whose fresh pages cost
// more than scoring a 10 kHz estimate on a virtual machine: a matrix builds it once per
// scenario in the parent process, whose cell workers and runs share it (as they share the
// rest intervals, which scan the whole truth: 6% of a matrix's CPU when every run did it).
#pragma once

#include "scoring/rest_periods.hpp"
#include "series/truth_interpolation.hpp"

#include <cstddef>
#include <memory>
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

    // (q, qd, qdd) of `joint` at report i: derivative_order 0, 1, 2, read from the row-major
    // series: the coarse delay grid reads every joint at one report at a time.
    double knot(std::size_t joint, std::size_t report, int derivative_order) const {
        return knots(report, derivative_order)[joint];
    }
    // The row of every joint's q, qd or qdd at report i (joint_count() values).
    const double* knots(std::size_t report, int derivative_order) const {
        return rows_[derivative_order] + report * joints_;
    }
    IntervalData interval(std::size_t joint, std::size_t interval) const {
        const double* q = column(joint, 0) + interval;
        const double* qd = column(joint, 1) + interval;
        const double* qdd = column(joint, 2) + interval;
        return {q[0], q[1] - q[0], qd[0], qdd[0], qd[1], qdd[1]};
    }
    // The joint's q, qd or qdd (derivative_order 0, 1, 2) at every report, contiguous.
    const double* column(std::size_t joint, int derivative_order) const {
        return columns_.data() + (static_cast<std::size_t>(derivative_order) * joints_ + joint) * reports_;
    }

    // The joint's rest intervals under `settings`: those found at construction when the
    // settings are the same, found afresh otherwise.
    std::vector<RestInterval> rest_intervals(std::size_t joint, const RestSettings& settings) const;

private:
    TruthInterpolator interpolator_;
    std::size_t joints_;
    std::size_t reports_;
    const double* rows_[3];        // the series' q, qd, qdd, row-major
    std::vector<double> columns_;  // [derivative order][joint][report]
    RestSettings rest_settings_;
    std::vector<std::vector<RestInterval>> rest_;  // per joint
};

// The truth prepared for scoring once for many runs, or null when it cannot be (the error the
// constructor would throw is then each run's own, from scoring the raw truth).
std::unique_ptr<ScoringTruth> prepare_scoring_truth(const KinematicSeries& truth);

}  // namespace estbench
