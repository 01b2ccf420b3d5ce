// trajectory: {type: waypoints, ...} -> a JointSegmentTrajectory and the payload events.
#include "scenario/joint_targets.hpp"
#include "scenario/scenario_angles.hpp"
#include "scenario/trajectory_readers.hpp"
#include "trajectory/joint_segment_trajectory.hpp"
#include "trajectory/segment_timing.hpp"

#include <sstream>

namespace estbench {

namespace {

std::string format_number(double value, int precision = 4) {
    std::ostringstream text;
    text.precision(precision);
    text << value;
    return text.str();
}

std::vector<double> speed_limits_rad_s(const RobotDescription& robot) {
    std::vector<double> limits;
    for (const JointDescription& joint : robot.joints) limits.push_back(joint.velocity_limit_rad_s);
    return limits;
}

}  // namespace

std::vector<double> default_configuration(const RobotDescription& robot) {
    if (robot.home_q_rad.size() == robot.joint_count()) return robot.home_q_rad;
    return std::vector<double>(robot.joint_count(), 0.0);
}

TrajectoryReading read_waypoint_trajectory(const ScenarioNode& trajectory,
                                           const RobotDescription& robot, bool has_payload) {
    trajectory.require_mapping({"type", "speed_limit_fraction", "acceleration_limit_deg_s2", "start",
                                "start_dwell_s", "waypoints"});
    SegmentTimingPolicy policy;
    policy.speed_limit_fraction = 0.8;
    policy.acceleration_limit_rad_s2 = degrees_to_radians(200.0);
    policy.rounding_s = 0.01;
    if (const ScenarioNode f = trajectory.child("speed_limit_fraction"); f.present()) {
        policy.speed_limit_fraction = f.as_positive_number();
        if (policy.speed_limit_fraction > 1.0) f.fail("expected a fraction in (0, 1]");
    }
    if (const ScenarioNode a = trajectory.child("acceleration_limit_deg_s2"); a.present())
        policy.acceleration_limit_rad_s2 = degrees_to_radians(a.as_non_negative_number());
    const std::vector<double> limits = speed_limits_rad_s(robot);
    for (std::size_t j = 0; j < limits.size(); ++j)
        if (!(limits[j] > 0.0))
            trajectory.fail("robot joint " + robot.joints[j].name +
                            " has no speed limit, so move durations cannot be computed");

    // Where the motion starts.
    std::vector<double> start_q = default_configuration(robot);
    if (const ScenarioNode start = trajectory.child("start"); start.present()) {
        start.require_mapping({ESTBENCH_TARGET_KEYS});
        start_q = read_joint_target(start, robot, start_q);
    } else {
        check_joint_ranges(trajectory, robot, start_q);
    }

    TrajectoryReading reading;
    std::vector<JointSegment> segments;
    double time_s = 0.0;
    reading.milestones.push_back({"start", 0.0});
    if (const ScenarioNode dwell = trajectory.child("start_dwell_s"); dwell.present()) {
        const double dwell_s = dwell.as_non_negative_number();
        if (dwell_s > 0.0) {
            segments.push_back({start_q, dwell_s});
            time_s += dwell_s;
        }
    }

    const ScenarioNode waypoints = trajectory.required("waypoints");
    waypoints.require_list();
    std::vector<double> previous_q = start_q;
    bool holding = false;
    for (std::size_t i = 0; i < waypoints.size(); ++i) {
        const ScenarioNode waypoint = waypoints.element(i);
        waypoint.require_mapping({"name", ESTBENCH_TARGET_KEYS, "duration_s", "dwell_s", "event"});
        const std::string name = waypoint.child("name").present()
                                     ? waypoint.child("name").as_identifier()
                                     : "waypoint_" + std::to_string(i + 1);
        const std::string label = waypoint.key() + " (" + name + ")";
        const ScenarioNode labelled(waypoint.file(), waypoint.yaml(), label, waypoint.line());
        const std::vector<double> target_q = read_joint_target(labelled, robot, previous_q);

        double duration_s = 0.0;
        if (const ScenarioNode given = labelled.child("duration_s"); given.present()) {
            duration_s = given.as_positive_number();
            if (const auto violation = find_speed_limit_violation(previous_q, target_q, duration_s, limits)) {
                const std::size_t j = violation->joint;
                given.fail("a " + format_number(duration_s) + " s move is faster than the limits allow: joint " +
                           std::to_string(j + 1) + " (" + robot.joints[j].name + ") would peak at " +
                           format_number(radians_to_degrees(violation->peak_speed_rad_s)) +
                           " °/s, above its limit of " +
                           format_number(radians_to_degrees(violation->limit_rad_s)) +
                           " °/s; it needs at least " + format_number(violation->shortest_duration_s) +
                           " s (omit duration_s for the shortest move within the limits)");
            }
        } else {
            duration_s = shortest_segment_duration_s(previous_q, target_q, limits, policy);
        }
        segments.push_back({target_q, duration_s});
        time_s += duration_s;
        reading.milestones.push_back({name, time_s});

        if (const ScenarioNode event = labelled.child("event"); event.present()) {
            const std::string kind = event.as_choice({"grasp", "release"});
            if (!has_payload) event.fail(kind + " needs a payload: section describing the object");
            if (kind == "grasp" && holding) event.fail("grasp while the hand already holds the payload");
            if (kind == "release" && !holding) event.fail("release while the hand holds nothing");
            holding = kind == "grasp";
            reading.payload_events.push_back({time_s, holding});
            reading.milestones.push_back({kind, time_s});
        }
        if (const ScenarioNode dwell = labelled.child("dwell_s"); dwell.present()) {
            const double dwell_s = dwell.as_non_negative_number();
            if (dwell_s > 0.0) {
                segments.push_back({target_q, dwell_s});
                time_s += dwell_s;
            }
        }
        previous_q = target_q;
    }
    reading.reference = std::make_shared<JointSegmentTrajectory>(start_q, std::move(segments));
    return reading;
}

}  // namespace estbench
