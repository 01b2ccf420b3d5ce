// Reference trajectories played one after another: piece i runs on its own clock from the
// moment piece i - 1 ends. Used when a waypoint list mixes joint moves and Cartesian paths.
// Each piece must start where the previous ended, at rest (moves, dwells and paths all do), so
// the chain is continuous in q, qd and qdd.
#pragma once

#include "trajectory/reference_trajectory.hpp"

#include <memory>
#include <vector>

namespace estbench {

class ChainedTrajectory final : public ReferenceTrajectory {
public:
    // Throws TrajectoryError on no pieces or pieces with different joint counts.
    explicit ChainedTrajectory(std::vector<std::shared_ptr<const ReferenceTrajectory>> pieces);

    std::size_t joint_count() const override { return pieces_.front()->joint_count(); }
    double duration_s() const override { return starts_s_.back(); }
    void evaluate(double t_s, double* q_rad, double* qd_rad_s, double* qdd_rad_s2) const override;

private:
    std::vector<std::shared_ptr<const ReferenceTrajectory>> pieces_;
    std::vector<double> starts_s_;  // pieces_.size() + 1 cumulative start times
};

}  // namespace estbench
