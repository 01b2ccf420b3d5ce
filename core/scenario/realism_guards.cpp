#include "scenario/realism_guards.hpp"

#include "scenario/scenario_angles.hpp"

#include <cstdio>

namespace estbench {

namespace {

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

const char* kOptOut = "allow_unrealistic: true simulates it anyway";

// "file:line: key (name)" of the segment running at t_s: where to look in the file.
std::string place_at(const Scenario& scenario, double t_s) {
    for (const ScenarioSegment& segment : scenario.segments)
        if (t_s <= segment.start_s + segment.duration_s + 1e-12)
            return segment.where + " (" + segment.name + ", " + format("%.3f", segment.start_s) + " .. " +
                   format("%.3f", segment.start_s + segment.duration_s) + " s)";
    return scenario.file.string() + ": trajectory";
}

}  // namespace

ScenarioRealismBounds read_realism_bounds(const ScenarioNode& root) {
    ScenarioRealismBounds bounds;
    bounds.where = root.file().string() + ": realism (defaults)";
    if (const ScenarioNode allow = root.child("allow_unrealistic"); allow.present())
        bounds.allow_unrealistic = allow.as_bool();
    const ScenarioNode node = root.child("realism");
    if (!node.present()) return bounds;
    bounds.where = node.where();
    node.require_mapping({"workspace_floor_z_m", "speed_limit_margin", "tracking_error_bound_rad",
                          "torque_saturation_fraction"});
    if (const ScenarioNode f = node.child("workspace_floor_z_m"); f.present()) bounds.workspace_floor_z_m = f.as_number();
    if (const ScenarioNode m = node.child("speed_limit_margin"); m.present()) {
        bounds.speed_limit_margin = m.as_non_negative_number();
        if (bounds.speed_limit_margin > 1.0) m.fail("expected a fraction in [0, 1] (0.1: 10 % above the limit)");
    }
    if (const ScenarioNode t = node.child("tracking_error_bound_rad"); t.present())
        bounds.tracking_error_bound_rad = t.as_positive_number();
    if (const ScenarioNode s = node.child("torque_saturation_fraction"); s.present()) {
        bounds.torque_saturation_fraction = s.as_non_negative_number();
        if (bounds.torque_saturation_fraction > 1.0) s.fail("expected a fraction in [0, 1]");
    }
    return bounds;
}

void check_payload_rating(const ScenarioNode& mass_node, double mass_kg, const RobotDescription& robot,
                          const ScenarioRealismBounds& bounds) {
    if (bounds.allow_unrealistic || !robot.rated_payload_kg || mass_kg <= *robot.rated_payload_kg) return;
    mass_node.fail("a " + format("%g", mass_kg) + " kg payload is above the robot's rated payload of " +
                   format("%g kg", *robot.rated_payload_kg) + " (" + robot.rated_payload_where +
                   "); a real " + robot.name + " would not carry it (" + kOptOut + ")");
}

void check_above_floor(const ScenarioNode& node, const Point3& position_m, const std::string& what,
                       const ScenarioRealismBounds& bounds) {
    if (bounds.allow_unrealistic || position_m[2] >= bounds.workspace_floor_z_m - 1e-9) return;
    node.fail(what + " puts the end effector at z = " + format("%.4f", position_m[2]) + " m, " +
              format("%.4f", bounds.workspace_floor_z_m - position_m[2]) + " m below the workspace floor at z = " +
              format("%g", bounds.workspace_floor_z_m) + " m (" + bounds.where + ".workspace_floor_z_m; " +
              kOptOut + ")");
}

std::optional<std::string> simulated_realism_violation(const Scenario& scenario, const ScenarioRealism& realism) {
    const ScenarioRealismBounds& b = scenario.realism;
    if (b.allow_unrealistic) return std::nullopt;
    const std::string head = "scenario '" + scenario.name + "' is not realistic: ";
    const std::string tail = std::string(" (") + kOptOut + ")";
    for (std::size_t j = 0; j < realism.joints.size(); ++j) {
        const JointRealism& joint = realism.joints[j];
        if (joint.saturated_fraction > b.torque_saturation_fraction)
            return head + "joint " + std::to_string(j + 1) + " (" + joint.joint_name + ") saturates its actuator (" +
                   format("%.2f", joint.torque_limit_nm) + " N·m) for " +
                   format("%.1f %%", 100.0 * joint.saturated_fraction) + " of the time, first at t = " +
                   format("%.3f s", joint.first_saturation_time_s) + " in " +
                   place_at(scenario, joint.first_saturation_time_s) + "; allowed: " +
                   format("%.1f %%", 100.0 * b.torque_saturation_fraction) + " (" + b.where +
                   ".torque_saturation_fraction)" + tail;
    }
    for (std::size_t j = 0; j < realism.joints.size(); ++j) {
        const JointRealism& joint = realism.joints[j];
        if (joint.speed_limit_rad_s > 0.0 && joint.peak_speed_rad_s > (1.0 + b.speed_limit_margin) * joint.speed_limit_rad_s)
            return head + "joint " + std::to_string(j + 1) + " (" + joint.joint_name + ") reaches " +
                   format("%.1f", radians_to_degrees(joint.peak_speed_rad_s)) + " °/s at t = " +
                   format("%.3f s", joint.peak_speed_time_s) + " in " + place_at(scenario, joint.peak_speed_time_s) +
                   ", " + format("%.0f %%", 100.0 * joint.peak_speed_rad_s / joint.speed_limit_rad_s) +
                   " of its " + format("%.0f", radians_to_degrees(joint.speed_limit_rad_s)) +
                   " °/s limit; allowed: " + format("%.0f %%", 100.0 * (1.0 + b.speed_limit_margin)) + " (" +
                   b.where + ".speed_limit_margin)" + tail;
    }
    if (realism.max_tracking_error_rad > b.tracking_error_bound_rad)
        return head + "the arm tracks its reference " + format("%.4g", realism.max_tracking_error_rad) +
               " rad off (joint " + std::to_string(realism.max_tracking_error_joint + 1) + ", t = " +
               format("%.3f s", realism.max_tracking_error_time_s) + " in " +
               place_at(scenario, realism.max_tracking_error_time_s) + "); allowed: " +
               format("%.4g", b.tracking_error_bound_rad) + " rad (" + b.where + ".tracking_error_bound_rad)" + tail;
    return std::nullopt;
}

}  // namespace estbench
