#include "scenario/scenario_realism.hpp"

#include <algorithm>
#include <cmath>

namespace estbench {

ScenarioRealism summarize_realism(const Scenario& scenario, const SimulationResult& result,
                                  double report_rate_hz) {
    ScenarioRealism realism;
    realism.scenario = scenario.name;
    realism.duration_s = scenario.duration_s;
    realism.report_rate_hz = report_rate_hz;
    realism.wall_time_s = result.wall_time_s;
    realism.max_tracking_error_rad = result.max_tracking_error_rad;
    realism.integrator_steps = result.integrator_steps;
    const KinematicSeries& truth = result.truth;
    const std::size_t samples = truth.sample_count();
    double worst_tracking = -1.0;
    for (std::size_t j = 0; j < scenario.robot.joint_count(); ++j) {
        const JointDescription& description = scenario.robot.joints[j];
        JointRealism joint;
        joint.joint_name = description.name;
        joint.speed_limit_rad_s = description.velocity_limit_rad_s;
        joint.torque_limit_nm = description.peak_torque_nm;
        std::size_t saturated = 0;
        for (std::size_t k = 0; k < samples; ++k) {
            const double speed = std::abs(truth.velocity_rad_s.at(k, j));
            if (speed > joint.peak_speed_rad_s) {
                joint.peak_speed_rad_s = speed;
                joint.peak_speed_time_s = truth.time_s[k];
            }
            joint.peak_acceleration_rad_s2 =
                std::max(joint.peak_acceleration_rad_s2, std::abs(truth.acceleration_rad_s2.at(k, j)));
            if (k < result.applied_torque_nm.sample_count()) {
                const double torque = std::abs(result.applied_torque_nm.at(k, j));
                joint.peak_torque_nm = std::max(joint.peak_torque_nm, torque);
                if (joint.torque_limit_nm > 0.0 && torque >= 0.999 * joint.torque_limit_nm) {
                    if (saturated == 0) joint.first_saturation_time_s = truth.time_s[k];
                    ++saturated;
                }
            }
        }
        joint.saturated_fraction = samples == 0 ? 0.0 : static_cast<double>(saturated) / samples;
        realism.joints.push_back(joint);
        // Where the tracking is worst (the simulation reports only the figure).
        for (std::size_t k = 0; k < samples && k < result.reference_q_rad.sample_count(); ++k) {
            const double error = std::abs(truth.position_rad.at(k, j) - result.reference_q_rad.at(k, j));
            if (error > worst_tracking) {
                worst_tracking = error;
                realism.max_tracking_error_joint = j;
                realism.max_tracking_error_time_s = truth.time_s[k];
            }
        }
    }
    return realism;
}

}  // namespace estbench
