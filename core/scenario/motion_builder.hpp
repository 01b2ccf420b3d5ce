// Assembles the waypoint trajectory piece by piece -- joint moves, dwells and Cartesian paths
// -- and records each as a ScenarioSegment for `estbench simulate --plan` and the realism
// guard's messages. A list of moves and dwells alone stays one JointSegmentTrajectory (so the
// truths of existing scenarios do not change); with a path in it, a ChainedTrajectory.
#pragma once

#include "scenario/scenario.hpp"
#include "trajectory/joint_path_trajectory.hpp"
#include "trajectory/joint_segment_trajectory.hpp"

#include <memory>
#include <string>
#include <vector>

namespace estbench {

class MotionBuilder {
public:
    explicit MotionBuilder(std::vector<double> start_q_rad);

    const std::vector<double>& current_q_rad() const { return current_q_rad_; }
    double time_s() const { return time_s_; }

    // A minimum-jerk move to target_q_rad (kind "move") or a dwell (kind "dwell").
    void add_move(const std::string& name, const std::string& kind, const std::string& where,
                  const std::vector<double>& target_q_rad, double duration_s);
    // A Cartesian path; `segment` carries the name, kind, where, curve, orientation and knots.
    void add_path(ScenarioSegment segment, std::shared_ptr<const JointPathTrajectory> path);

    // The finished reference, and the segments with their reference peaks (sampled at 1 kHz).
    std::shared_ptr<const ReferenceTrajectory> build();
    std::vector<ScenarioSegment> take_segments() { return std::move(segments_); }

private:
    struct Piece {
        std::vector<JointSegment> moves;              // a run of moves and dwells, or
        std::shared_ptr<const JointPathTrajectory> path;  // one path
        std::vector<double> start_q_rad;
    };
    std::vector<double> start_q_rad_;
    std::vector<double> current_q_rad_;
    double time_s_ = 0.0;
    std::vector<Piece> pieces_;
    std::vector<ScenarioSegment> segments_;
};

}  // namespace estbench
