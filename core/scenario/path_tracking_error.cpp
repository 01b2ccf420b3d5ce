#include "scenario/path_tracking_error.hpp"

#include "sim/simulation.hpp"

#include <algorithm>
#include <cmath>

namespace estbench {

namespace {

double distance(const Point3& a, const Point3& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }

}  // namespace

std::vector<PathTrackingError> path_tracking_errors(const Scenario& scenario, const KinematicSeries& truth) {
    std::vector<PathTrackingError> errors;
    const std::size_t n = truth.joint_count();
    for (const ScenarioSegment& segment : scenario.segments) {
        if (!segment.curve || !segment.path) continue;
        std::vector<std::size_t> reports;
        for (std::size_t k = 0; k < truth.sample_count(); ++k)
            if (truth.time_s[k] >= segment.start_s && truth.time_s[k] <= segment.start_s + segment.duration_s)
                reports.push_back(k);
        std::vector<std::vector<double>> truth_q, reference_q;
        std::vector<double> q(n), qd(n), qdd(n);
        for (std::size_t k : reports) {
            std::vector<double> row(n);
            for (std::size_t j = 0; j < n; ++j) row[j] = truth.position_rad.at(k, j);
            truth_q.push_back(row);
            segment.path->evaluate(truth.time_s[k] - segment.start_s, q.data(), qd.data(), qdd.data());
            reference_q.push_back(q);
        }
        const std::vector<Pose> truth_hand = forward_kinematics_path(scenario.robot, truth_q);
        const std::vector<Pose> reference_hand = forward_kinematics_path(scenario.robot, reference_q);
        PathTrackingError error;
        error.segment = segment.name;
        error.kind = segment.kind;
        error.min_hand_speed_m_s = INFINITY;
        const SmoothTimeLaw& law = segment.path->time_law();
        for (std::size_t i = 0; i < reports.size(); ++i) {
            const double local_t = truth.time_s[reports[i]] - segment.start_s;
            const Point3 commanded = segment.curve->position_m(law.evaluate(local_t).position);
            error.max_truth_error_m = std::max(error.max_truth_error_m, distance(truth_hand[i].position_m, commanded));
            error.max_reference_error_m =
                std::max(error.max_reference_error_m, distance(reference_hand[i].position_m, commanded));
            // The hand's speed between neighbouring reports, during the constant-rate part.
            if (i > 0 && local_t > law.ramp_s() && local_t < law.duration_s() - law.ramp_s()) {
                const double dt = truth.time_s[reports[i]] - truth.time_s[reports[i - 1]];
                error.min_hand_speed_m_s = std::min(
                    error.min_hand_speed_m_s, distance(truth_hand[i].position_m, truth_hand[i - 1].position_m) / dt);
            }
        }
        if (!std::isfinite(error.min_hand_speed_m_s)) error.min_hand_speed_m_s = 0.0;
        errors.push_back(error);
    }
    return errors;
}

}  // namespace estbench
