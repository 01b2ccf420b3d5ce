// trajectory: {type: sinusoids | chirp, ...} -> an OscillationTrajectory, checked against the
// joint ranges and speed limits by a dense scan (the ramps have no simple closed-form peak).
#include "scenario/joint_targets.hpp"
#include "scenario/number_text.hpp"
#include "scenario/scenario_angles.hpp"
#include "scenario/trajectory_readers.hpp"
#include "trajectory/oscillation_trajectory.hpp"
#include "trajectory/trajectory_scan.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace estbench {

namespace {

// A frequency in [0, max_oscillation_frequency_hz] (or (0, max] when it must be positive).
double read_frequency_hz(const ScenarioNode& node, bool positive) {
    const double hz = positive ? node.as_positive_number() : node.as_non_negative_number();
    if (hz > max_oscillation_frequency_hz)
        node.fail("expected at most " + format_number(max_oscillation_frequency_hz) +
                  " Hz (the fastest oscillation a scenario may ask of a joint)");
    return hz;
}

}  // namespace

TrajectoryReading read_oscillation_trajectory(const ScenarioNode& trajectory,
                                              const RobotDescription& robot, const std::string& type) {
    const bool chirp = type == "chirp";
    if (chirp)
        trajectory.require_mapping({"type", "duration_s", "ramp_in_s", "ramp_out_s", "centre", "sweep",
                                    "start_frequency_hz", "end_frequency_hz", "joints"});
    else
        trajectory.require_mapping({"type", "duration_s", "ramp_in_s", "ramp_out_s", "centre", "joints"});

    const ScenarioNode duration = trajectory.required("duration_s");
    const double duration_s = duration.as_positive_number();
    if (duration_s > max_scenario_duration_s)
        duration.fail("expected at most " + format_number(max_scenario_duration_s) +
                      " s (the longest motion a scenario may describe)");
    double ramp_in_s = 1.0;
    if (const ScenarioNode r = trajectory.child("ramp_in_s"); r.present()) ramp_in_s = r.as_non_negative_number();
    double ramp_out_s = ramp_in_s;
    if (const ScenarioNode r = trajectory.child("ramp_out_s"); r.present()) ramp_out_s = r.as_non_negative_number();
    if (ramp_in_s + ramp_out_s > duration_s) {
        const ScenarioNode ramp_out = trajectory.child("ramp_out_s");
        (ramp_out.present() ? ramp_out : trajectory.child("ramp_in_s"))
            .fail("ramp_in_s + ramp_out_s exceed duration_s");
    }

    std::vector<double> centre_q = default_configuration(robot);
    if (const ScenarioNode centre = trajectory.child("centre"); centre.present()) {
        centre.require_mapping({ESTBENCH_TARGET_KEYS});
        ArmKinematics kinematics(robot);
        centre_q = read_joint_target(centre, kinematics, centre_q);
    }

    FrequencySweep sweep = FrequencySweep::constant;
    double start_hz = 0.0, end_hz = 0.0;
    if (chirp) {
        sweep = FrequencySweep::linear;
        if (const ScenarioNode s = trajectory.child("sweep"); s.present())
            sweep = s.as_choice({"linear", "exponential"}) == "linear" ? FrequencySweep::linear
                                                                        : FrequencySweep::exponential;
        const bool exponential = sweep == FrequencySweep::exponential;
        start_hz = read_frequency_hz(trajectory.required("start_frequency_hz"), exponential);
        end_hz = read_frequency_hz(trajectory.required("end_frequency_hz"), exponential);
    }

    const ScenarioNode joints = trajectory.required("joints");
    joints.require_list(robot.joint_count());
    std::vector<JointOscillation> oscillations;
    for (std::size_t j = 0; j < joints.size(); ++j) {
        const ScenarioNode joint = joints.element(j);
        if (chirp)
            joint.require_mapping({"amplitude_deg", "amplitude_rad", "phase_deg", "phase_rad",
                                   "offset_deg", "offset_rad"});
        else
            joint.require_mapping({"amplitude_deg", "amplitude_rad", "frequency_hz", "phase_deg",
                                   "phase_rad", "offset_deg", "offset_rad"});
        JointOscillation oscillation;
        const auto amplitude = read_angle_rad(joint, "amplitude");
        if (!amplitude) joint.fail("missing amplitude_deg or amplitude_rad");
        if (*amplitude < 0.0) joint.fail("the amplitude must be >= 0");
        oscillation.amplitude_rad = *amplitude;
        oscillation.offset_rad = read_angle_rad(joint, "offset").value_or(centre_q[j]);
        const double phase_rad = read_angle_rad(joint, "phase").value_or(0.0);
        if (chirp) {
            oscillation.phase = chirp_phase_law(sweep, start_hz, end_hz, duration_s, phase_rad);
        } else {
            oscillation.phase =
                constant_phase_law(read_frequency_hz(joint.required("frequency_hz"), false), phase_rad);
        }
        oscillations.push_back(oscillation);
    }

    double highest_hz = std::max(start_hz, end_hz);
    for (const JointOscillation& o : oscillations) highest_hz = std::max(highest_hz, o.phase.end_frequency_hz);
    auto reference = std::make_shared<OscillationTrajectory>(oscillations, duration_s, ramp_in_s, ramp_out_s);

    // At least 200 samples per period of the fastest oscillation, and 1 kHz.
    const double scan_rate_hz = std::max(1000.0, 200.0 * highest_hz);
    const std::vector<JointExtremes> extremes = scan_trajectory(*reference, scan_rate_hz);
    for (std::size_t j = 0; j < extremes.size(); ++j) {
        const JointDescription& description = robot.joints[j];
        const ScenarioNode joint = joints.element(j);
        const std::string label = "joint " + std::to_string(j + 1) + " (" + description.name + ")";
        if ((description.lower_rad && extremes[j].min_q_rad < *description.lower_rad) ||
            (description.upper_rad && extremes[j].max_q_rad > *description.upper_rad))
            joint.fail(label + " would swing over " + format_number(radians_to_degrees(extremes[j].min_q_rad)) +
                       "° .. " + format_number(radians_to_degrees(extremes[j].max_q_rad)) +
                       "°, outside its range " +
                       format_number(radians_to_degrees(description.lower_rad.value_or(-INFINITY))) + "° .. " +
                       format_number(radians_to_degrees(description.upper_rad.value_or(INFINITY))) + "°");
        if (description.velocity_limit_rad_s > 0.0 &&
            extremes[j].peak_speed_rad_s > description.velocity_limit_rad_s)
            joint.fail(label + " would reach " +
                       format_number(radians_to_degrees(extremes[j].peak_speed_rad_s)) + " °/s at t = " +
                       format_number(extremes[j].peak_speed_time_s) + " s, faster than its limit of " +
                       format_number(radians_to_degrees(description.velocity_limit_rad_s)) +
                       " °/s: lower the amplitude or the frequency");
    }

    TrajectoryReading reading;
    reading.reference = reference;
    reading.milestones = {{"start", 0.0}, {"ramp_in_done", ramp_in_s},
                          {"ramp_out_start", duration_s - ramp_out_s}, {"end", duration_s}};
    return reading;
}

}  // namespace estbench
