#include "trajectory/chained_trajectory.hpp"

#include "trajectory/trajectory_error.hpp"

#include <algorithm>
#include <string>

namespace estbench {

ChainedTrajectory::ChainedTrajectory(std::vector<std::shared_ptr<const ReferenceTrajectory>> pieces)
    : pieces_(std::move(pieces)) {
    if (pieces_.empty()) throw TrajectoryError("chained trajectory: no pieces");
    starts_s_.push_back(0.0);
    for (std::size_t i = 0; i < pieces_.size(); ++i) {
        if (!pieces_[i] || pieces_[i]->joint_count() != pieces_.front()->joint_count())
            throw TrajectoryError("chained trajectory: piece " + std::to_string(i) + " has another joint count");
        starts_s_.push_back(starts_s_.back() + pieces_[i]->duration_s());
    }
}

void ChainedTrajectory::evaluate(double t_s, double* q_rad, double* qd_rad_s, double* qdd_rad_s2) const {
    // The last piece that starts at or before t (the last piece holds its end state after it).
    const auto after = std::upper_bound(starts_s_.begin(), starts_s_.end() - 1, t_s);
    const std::size_t i = after == starts_s_.begin() ? 0 : static_cast<std::size_t>(after - starts_s_.begin()) - 1;
    pieces_[i]->evaluate(t_s - starts_s_[i], q_rad, qd_rad_s, qdd_rad_s2);
}

}  // namespace estbench
