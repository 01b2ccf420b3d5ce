// trajectory: {type: waypoints, ...} -> the reference (joint moves, dwells, Cartesian paths),
// its segments and the payload events.
#include "scenario/cartesian_path_reader.hpp"
#include "scenario/joint_targets.hpp"
#include "scenario/limit_messages.hpp"
#include "scenario/motion_builder.hpp"
#include "scenario/number_text.hpp"
#include "scenario/realism_guards.hpp"
#include "scenario/scenario_angles.hpp"
#include "scenario/trajectory_readers.hpp"
#include "trajectory/joint_segment_trajectory.hpp"
#include "trajectory/move_limit_check.hpp"
#include "trajectory/segment_timing.hpp"

#include <sstream>

namespace estbench {

namespace {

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

TrajectoryReading read_waypoint_trajectory(const ScenarioNode& trajectory, const RobotDescription& robot,
                                           bool has_payload, const ScenarioRealismBounds& realism) {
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
    ArmKinematics kinematics(robot);  // one set of models for every target and path
    std::vector<double> start_q = default_configuration(robot);
    if (const ScenarioNode start = trajectory.child("start"); start.present()) {
        start.require_mapping({ESTBENCH_TARGET_KEYS});
        start_q = read_joint_target(start, kinematics, start_q);
        check_above_floor(start, kinematics.forward(start_q).position_m, "the start", realism);
    } else {
        check_joint_ranges(trajectory, robot, start_q);
    }

    TrajectoryReading reading;
    MotionBuilder builder(start_q);
    reading.milestones.push_back({"start", 0.0});
    if (const ScenarioNode dwell = trajectory.child("start_dwell_s"); dwell.present()) {
        const double dwell_s = dwell.as_non_negative_number();
        if (dwell_s > 0.0) builder.add_move("start_dwell", "dwell", dwell.where(), start_q, dwell_s);
    }
    const PathReadingContext path_context{kinematics, policy, limits, realism};

    const ScenarioNode waypoints = trajectory.required("waypoints");
    waypoints.require_list();
    bool holding = false;
    for (std::size_t i = 0; i < waypoints.size(); ++i) {
        const ScenarioNode waypoint = waypoints.element(i);
        waypoint.require_mapping({"name", ESTBENCH_TARGET_KEYS, "curve", "duration_s", "dwell_s", "event"});
        const std::string name = waypoint.child("name").present()
                                     ? waypoint.child("name").as_identifier()
                                     : "waypoint_" + std::to_string(i + 1);
        const std::string label = waypoint.key() + " (" + name + ")";
        const ScenarioNode labelled(waypoint.file(), waypoint.yaml(), label, waypoint.line());
        const std::vector<double> previous_q = builder.current_q_rad();

        if (labelled.child("curve").present()) {
            read_cartesian_path(labelled, name, path_context, builder);
        } else {
            const std::vector<double> target_q = read_joint_target(labelled, kinematics, previous_q);
            check_above_floor(labelled, kinematics.forward(target_q).position_m, "the target", realism);
            double duration_s = 0.0;
            if (const ScenarioNode given = labelled.child("duration_s"); given.present()) {
                duration_s = given.as_positive_number();
                const MoveLimitCheck check = check_move_limits(previous_q, target_q, duration_s, limits,
                                                               policy.acceleration_limit_rad_s2, policy.rounding_s);
                if (!check.violations.empty())
                    given.fail("a " + format_number(duration_s) + " s move is faster than the limits allow: " +
                               describe_limit_excesses(robot, check.violations) + "; it needs at least " +
                               format_number(check.shortest_duration_s) +
                               " s for all of them (omit duration_s for the shortest move within "
                               "speed_limit_fraction of the limits)");
            } else {
                duration_s = shortest_segment_duration_s(previous_q, target_q, limits, policy);
            }
            builder.add_move(name, "move", labelled.where(), target_q, duration_s);
        }
        reading.milestones.push_back({name, builder.time_s()});

        if (const ScenarioNode event = labelled.child("event"); event.present()) {
            const std::string kind = event.as_choice({"grasp", "release"});
            if (!has_payload) event.fail(kind + " needs a payload: section describing the object");
            if (kind == "grasp" && holding) event.fail("grasp while the hand already holds the payload");
            if (kind == "release" && !holding) event.fail("release while the hand holds nothing");
            holding = kind == "grasp";
            reading.payload_events.push_back({builder.time_s(), holding});
            reading.milestones.push_back({kind, builder.time_s()});
        }
        if (const ScenarioNode dwell = labelled.child("dwell_s"); dwell.present()) {
            const double dwell_s = dwell.as_non_negative_number();
            if (dwell_s > 0.0)
                builder.add_move(name + "_dwell", "dwell", dwell.where(), builder.current_q_rad(), dwell_s);
        }
    }
    reading.reference = builder.build();
    reading.segments = builder.take_segments();
    return reading;
}

}  // namespace estbench
