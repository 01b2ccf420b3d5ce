// A joint-space path through waypoints: consecutive rest-to-rest minimum-jerk moves, each joint
// moving in step with the others, and dwell segments that hold a target. Every segment starts
// and ends at rest, so velocity and acceleration are continuous everywhere.
#pragma once

#include "trajectory/reference_trajectory.hpp"

#include <cstddef>
#include <vector>

namespace estbench {

struct JointSegment {
    std::vector<double> target_q_rad;  // where the segment ends; equal to its start for a dwell
    double duration_s = 0.0;           // > 0
};

class JointSegmentTrajectory final : public ReferenceTrajectory {
public:
    // Starts at rest at start_q_rad; throws TrajectoryError on a joint-count mismatch or a
    // non-positive duration.
    JointSegmentTrajectory(std::vector<double> start_q_rad, std::vector<JointSegment> segments);

    std::size_t joint_count() const override { return start_q_rad_.size(); }
    double duration_s() const override;
    void evaluate(double t_s, double* q_rad, double* qd_rad_s, double* qdd_rad_s2) const override;

    // When segment i starts (s); segment_start_s(segment_count()) is the duration.
    double segment_start_s(std::size_t segment) const { return start_times_s_[segment]; }
    std::size_t segment_count() const { return segments_.size(); }

private:
    std::vector<double> start_q_rad_;
    std::vector<JointSegment> segments_;
    std::vector<double> start_times_s_;  // segment_count() + 1 entries, cumulative
};

}  // namespace estbench
