#include "trajectory/joint_segment_trajectory.hpp"

#include "trajectory/minimum_jerk.hpp"
#include "trajectory/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace estbench {

JointSegmentTrajectory::JointSegmentTrajectory(std::vector<double> start_q_rad,
                                               std::vector<JointSegment> segments)
    : start_q_rad_(std::move(start_q_rad)), segments_(std::move(segments)) {
    if (start_q_rad_.empty()) throw TrajectoryError("joint segment trajectory: no joints");
    start_times_s_.reserve(segments_.size() + 1);
    start_times_s_.push_back(0.0);
    for (std::size_t i = 0; i < segments_.size(); ++i) {
        const JointSegment& s = segments_[i];
        if (s.target_q_rad.size() != start_q_rad_.size())
            throw TrajectoryError("joint segment " + std::to_string(i) + ": " +
                                  std::to_string(s.target_q_rad.size()) + " joint targets for " +
                                  std::to_string(start_q_rad_.size()) + " joints");
        if (!(s.duration_s > 0.0) || !std::isfinite(s.duration_s))
            throw TrajectoryError("joint segment " + std::to_string(i) +
                                  ": duration must be positive and finite");
        start_times_s_.push_back(start_times_s_.back() + s.duration_s);
    }
}

double JointSegmentTrajectory::duration_s() const { return start_times_s_.back(); }

void JointSegmentTrajectory::evaluate(double t_s, double* q_rad, double* qd_rad_s,
                                      double* qdd_rad_s2) const {
    const std::size_t n = start_q_rad_.size();
    if (segments_.empty() || t_s >= duration_s()) {
        const std::vector<double>& end = segments_.empty() ? start_q_rad_ : segments_.back().target_q_rad;
        for (std::size_t j = 0; j < n; ++j) {
            q_rad[j] = end[j];
            qd_rad_s[j] = 0.0;
            qdd_rad_s2[j] = 0.0;
        }
        return;
    }
    // The segment holding t: the last one that starts at or before t.
    const auto after = std::upper_bound(start_times_s_.begin(), start_times_s_.end() - 1, t_s);
    const std::size_t i = after == start_times_s_.begin()
                              ? 0
                              : static_cast<std::size_t>(after - start_times_s_.begin()) - 1;
    const std::vector<double>& from = i == 0 ? start_q_rad_ : segments_[i - 1].target_q_rad;
    const JointSegment& segment = segments_[i];
    const double local_t_s = t_s - start_times_s_[i];
    for (std::size_t j = 0; j < n; ++j) {
        const ScalarMotion m =
            minimum_jerk_move(segment.target_q_rad[j] - from[j], segment.duration_s, local_t_s);
        q_rad[j] = from[j] + m.position;
        qd_rad_s[j] = m.velocity;
        qdd_rad_s2[j] = m.acceleration;
    }
}

}  // namespace estbench
