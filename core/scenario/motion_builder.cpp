#include "scenario/motion_builder.hpp"

#include "scenario/number_text.hpp"
#include "trajectory/chained_trajectory.hpp"

#include <algorithm>
#include <cmath>

namespace estbench {

namespace {

void check_total_duration(const std::string& where, double end_s) {
    if (!(end_s <= max_scenario_duration_s))
        throw ScenarioError(where + ": the motion would last " + format_number(end_s) + " s up to here; a scenario " +
                            "lasts at most " + format_number(max_scenario_duration_s) + " s");
}

}  // namespace

MotionBuilder::MotionBuilder(std::vector<double> start_q_rad)
    : start_q_rad_(start_q_rad), current_q_rad_(std::move(start_q_rad)) {}

void MotionBuilder::add_move(const std::string& name, const std::string& kind, const std::string& where,
                             const std::vector<double>& target_q_rad, double duration_s) {
    check_total_duration(where, time_s_ + duration_s);
    if (pieces_.empty() || pieces_.back().path) pieces_.push_back({{}, nullptr, current_q_rad_});
    pieces_.back().moves.push_back({target_q_rad, duration_s});
    ScenarioSegment segment;
    segment.name = name;
    segment.kind = kind;
    segment.where = where;
    segment.start_s = time_s_;
    segment.duration_s = duration_s;
    segment.end_q_rad = target_q_rad;
    segments_.push_back(std::move(segment));
    time_s_ += duration_s;
    current_q_rad_ = target_q_rad;
}

void MotionBuilder::add_path(ScenarioSegment segment, std::shared_ptr<const JointPathTrajectory> path) {
    check_total_duration(segment.where, time_s_ + path->duration_s());
    pieces_.push_back({{}, path, current_q_rad_});
    segment.start_s = time_s_;
    segment.duration_s = path->duration_s();
    segment.path = path;
    std::vector<double> q(path->joint_count()), qd(q.size()), qdd(q.size());
    path->evaluate(path->duration_s(), q.data(), qd.data(), qdd.data());
    segment.end_q_rad = q;
    segments_.push_back(std::move(segment));
    time_s_ += path->duration_s();
    current_q_rad_ = q;
}

std::shared_ptr<const ReferenceTrajectory> MotionBuilder::build() {
    std::shared_ptr<const ReferenceTrajectory> reference;
    if (pieces_.empty()) {
        reference = std::make_shared<JointSegmentTrajectory>(start_q_rad_, std::vector<JointSegment>{});
    } else if (pieces_.size() == 1 && !pieces_.front().path) {
        reference = std::make_shared<JointSegmentTrajectory>(start_q_rad_, pieces_.front().moves);
    } else {
        std::vector<std::shared_ptr<const ReferenceTrajectory>> chain;
        for (const Piece& piece : pieces_)
            chain.push_back(piece.path ? std::static_pointer_cast<const ReferenceTrajectory>(piece.path)
                                       : std::make_shared<JointSegmentTrajectory>(piece.start_q_rad, piece.moves));
        reference = std::make_shared<ChainedTrajectory>(std::move(chain));
    }
    // Each segment's peaks, sampled at 1 kHz and at its ends.
    const std::size_t n = reference->joint_count();
    std::vector<double> q(n), qd(n), qdd(n);
    for (ScenarioSegment& segment : segments_) {
        segment.peak_speed_rad_s.assign(n, 0.0);
        segment.peak_acceleration_rad_s2.assign(n, 0.0);
        const auto samples = static_cast<long>(std::ceil(segment.duration_s * 1000.0));
        for (long k = 0; k <= samples; ++k) {
            const double t = segment.start_s + std::min(segment.duration_s, k / 1000.0);
            reference->evaluate(t, q.data(), qd.data(), qdd.data());
            for (std::size_t j = 0; j < n; ++j) {
                segment.peak_speed_rad_s[j] = std::max(segment.peak_speed_rad_s[j], std::abs(qd[j]));
                segment.peak_acceleration_rad_s2[j] = std::max(segment.peak_acceleration_rad_s2[j], std::abs(qdd[j]));
            }
        }
    }
    return reference;
}

}  // namespace estbench
