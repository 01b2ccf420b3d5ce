#include "scenario/cartesian_path_reader.hpp"

#include "scenario/joint_targets.hpp"
#include "scenario/limit_messages.hpp"
#include "scenario/realism_guards.hpp"
#include "scenario/scenario_angles.hpp"
#include "sim/simulation.hpp"
#include "trajectory/cartesian_curve.hpp"
#include "trajectory/path_timing.hpp"
#include "trajectory/trajectory_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace estbench {

namespace {

constexpr double kKnotSpacingM = 0.005;

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string point_text(const Point3& p) {
    return "[" + format("%.4f", p[0]) + ", " + format("%.4f", p[1]) + ", " + format("%.4f", p[2]) + "] m";
}

Point3 point_of(const ScenarioNode& node) {
    const std::vector<double> xyz = node.as_numbers(3);
    return {xyz[0], xyz[1], xyz[2]};
}

Point3 normal_of(const ScenarioNode& curve) {
    const ScenarioNode normal = curve.child("normal");
    return normal.present() ? point_of(normal) : Point3{0.0, 0.0, 1.0};
}

double turns_of(const ScenarioNode& curve) {
    const ScenarioNode turns = curve.child("turns");
    if (!turns.present()) return 1.0;
    const double value = turns.as_number();
    if (value == 0.0) turns.fail("expected a non-zero number of turns (negative: the other way round)");
    return value;
}

std::shared_ptr<const CartesianCurve> read_curve(const ScenarioNode& curve, const Point3& hand_m) {
    if (!curve.yaml().IsMap()) curve.fail("expected a mapping with a kind: key (circle, figure_eight, through)");
    const std::string kind = curve.required("kind").as_choice({"circle", "figure_eight", "through"});
    try {
        if (kind == "circle") {
            curve.require_mapping({"kind", "center_m", "radius_m", "normal", "start_angle_deg", "start_angle_rad", "turns"});
            return make_circle(point_of(curve.required("center_m")), curve.required("radius_m").as_positive_number(),
                               normal_of(curve), read_angle_rad(curve, "start_angle").value_or(0.0), turns_of(curve));
        }
        if (kind == "figure_eight") {
            curve.require_mapping({"kind", "center_m", "half_width_m", "half_height_m", "normal", "turns"});
            const double half_width_m = curve.required("half_width_m").as_positive_number();
            const ScenarioNode height = curve.child("half_height_m");
            return make_figure_eight(point_of(curve.required("center_m")), half_width_m,
                                     height.present() ? height.as_positive_number() : 0.5 * half_width_m,
                                     normal_of(curve), turns_of(curve));
        }
        curve.require_mapping({"kind", "points_m"});
        const ScenarioNode points = curve.required("points_m");
        points.require_list();
        std::vector<Point3> through{hand_m};
        for (std::size_t i = 0; i < points.size(); ++i) through.push_back(point_of(points.element(i)));
        return make_via_point_curve(std::move(through));
    } catch (const TrajectoryError& e) {
        curve.fail(e.what());
    }
}

std::string orientation_text(const std::array<double, 9>& r) {
    // The hand's z axis is the third column of its rotation.
    return "the hand's z axis along [" + format("%.3f", r[2]) + ", " + format("%.3f", r[5]) + ", " +
           format("%.3f", r[8]) + "]";
}

}  // namespace

void read_cartesian_path(const ScenarioNode& waypoint, const std::string& name, const PathReadingContext& context,
                         MotionBuilder& builder) {
    const RobotDescription& robot = context.kinematics.robot();
    const ScenarioNode curve_node = waypoint.child("curve");
    if (waypoint.count_present({"q_deg", "q_rad", "named", "position_m", "offset_m"}) > 0)
        waypoint.fail("curve: replaces the target: give no q_deg, q_rad, named, position_m or offset_m with it");
    const Pose hand = context.kinematics.forward(builder.current_q_rad());
    const std::shared_ptr<const CartesianCurve> curve = read_curve(curve_node, hand.position_m);

    std::array<double, 9> orientation = hand.rotation;
    if (const auto rpy = read_angles_rad(waypoint, "orientation_rpy", 3))
        orientation = rotation_from_rpy((*rpy)[0], (*rpy)[1], (*rpy)[2]);

    // Knots every ~5 mm of arc, each checked against the floor before IK.
    const double length_m = curve->length_m();
    const auto knot_count = static_cast<std::size_t>(
        std::clamp(std::ceil(length_m / kKnotSpacingM) + 1.0, 16.0, 1001.0));
    std::vector<Pose> poses;
    for (std::size_t k = 0; k < knot_count; ++k) {
        const double u = static_cast<double>(k) / static_cast<double>(knot_count - 1);
        Pose pose;
        pose.position_m = curve->position_m(u);
        pose.rotation = orientation;
        check_above_floor(curve_node, pose.position_m, "the " + curve->kind() + " at u = " + format("%.3f", u),
                          context.realism);
        poses.push_back(pose);
    }
    const IkPathResult ik = context.kinematics.inverse_path(poses, builder.current_q_rad());
    if (ik.failed_knot) {
        const std::size_t k = *ik.failed_knot;
        curve_node.fail("the arm cannot follow the " + curve->kind() + ": no inverse-kinematics solution within "
                        "1e-05 m inside the joint limits at u = " +
                        format("%.3f", static_cast<double>(k) / (knot_count - 1)) + ", point " +
                        point_text(poses[k].position_m) + ", with " + orientation_text(orientation) +
                        " (knot " + std::to_string(k + 1) + " of " + std::to_string(knot_count) + ")");
    }
    // Branch continuity: neighbouring knots must be neighbouring configurations.
    double largest_step = 0.0;
    for (std::size_t k = 1; k < knot_count; ++k)
        for (std::size_t j = 0; j < robot.joint_count(); ++j) {
            const double step = std::abs(ik.q_rad[k][j] - ik.q_rad[k - 1][j]);
            largest_step = std::max(largest_step, step);
            if (step > kLargestKnotStepRad)
                curve_node.fail("inverse kinematics changes branch along the " + curve->kind() + ": joint " +
                                std::to_string(j + 1) + " (" + robot.joints[j].name + ") jumps " +
                                format("%.1f", radians_to_degrees(step)) + "° between u = " +
                                format("%.3f", (k - 1.0) / (knot_count - 1)) + " and " +
                                format("%.3f", static_cast<double>(k) / (knot_count - 1)) + " (point " +
                                point_text(poses[k].position_m) +
                                "): the curve passes through or near a singularity or a joint limit");
        }

    // The hand goes to the curve's start first when it is not there.
    const std::vector<double>& first = ik.q_rad.front();
    double start_offset = 0.0;
    for (std::size_t j = 0; j < first.size(); ++j)
        start_offset = std::max(start_offset, std::abs(first[j] - builder.current_q_rad()[j]));
    if (start_offset > 1e-9)
        builder.add_move(name + "_approach", "move", curve_node.where(), first,
                         shortest_segment_duration_s(builder.current_q_rad(), first, context.speed_limits_rad_s,
                                                     context.policy));

    PathLimits limits;
    limits.speed_limit_rad_s = context.speed_limits_rad_s;
    limits.speed_limit_fraction = context.policy.speed_limit_fraction;
    limits.acceleration_limit_rad_s2 = context.policy.acceleration_limit_rad_s2;
    limits.rounding_s = context.policy.rounding_s;
    PathTiming timing;
    try {
        if (const ScenarioNode given = waypoint.child("duration_s"); given.present()) {
            const double duration_s = given.as_positive_number();
            timing = path_timing_for_duration(ik.q_rad, duration_s, limits);
            if (!path_within_limits(timing, limits, 1.0)) {
                std::vector<JointLimitExcess> excesses;
                for (std::size_t j = 0; j < timing.peaks.size(); ++j) {
                    JointLimitExcess e;
                    e.joint = j;
                    e.peak_speed_rad_s = timing.peaks[j].peak_speed_rad_s;
                    e.speed_limit_rad_s = limits.speed_limit_rad_s[j];
                    e.peak_acceleration_rad_s2 = timing.peaks[j].peak_acceleration_rad_s2;
                    e.acceleration_limit_rad_s2 = limits.acceleration_limit_rad_s2;
                    e.over_speed = e.peak_speed_rad_s > e.speed_limit_rad_s * (1.0 + 1e-9);
                    e.over_acceleration = limits.acceleration_limit_rad_s2 > 0.0 &&
                                          e.peak_acceleration_rad_s2 > limits.acceleration_limit_rad_s2 * (1.0 + 1e-9);
                    if (e.over_speed || e.over_acceleration) excesses.push_back(e);
                }
                PathLimits whole = limits;
                whole.speed_limit_fraction = 1.0;
                const double needed_s = shortest_path_timing(ik.q_rad, whole).trajectory->duration_s();
                given.fail("a " + format("%g", duration_s) + " s " + curve->kind() +
                           " is faster than the limits allow: " + describe_limit_excesses(robot, excesses) +
                           "; it needs at least " + format("%g", needed_s) +
                           " s for all of them (omit duration_s for the shortest within speed_limit_fraction)");
            }
        } else {
            timing = shortest_path_timing(ik.q_rad, limits);
        }
    } catch (const TrajectoryError& e) {
        curve_node.fail(e.what());
    }

    ScenarioSegment segment;
    segment.name = name;
    segment.kind = curve->kind();
    segment.where = curve_node.where();
    segment.curve = curve;
    segment.orientation = orientation;
    segment.knots = knot_count;
    segment.largest_knot_step_rad = largest_step;
    builder.add_path(std::move(segment), timing.trajectory);
}

}  // namespace estbench
