// How hard a simulated scenario drives the arm, against the robot's limits: peak joint speeds
// against the speed limits, peak actuator torques against the actuators' peak torques, and how
// often the actuators saturated. Computed from the simulation's own output (the realized
// velocities and the applied, saturated torques).
#pragma once

#include "scenario/scenario.hpp"

#include <string>
#include <vector>

namespace estbench {

struct JointRealism {
    std::string joint_name;
    double peak_speed_rad_s = 0.0;          // max |qd| of the simulated motion
    double peak_speed_time_s = 0.0;         // when
    double speed_limit_rad_s = 0.0;         // the URDF's velocity limit
    double peak_acceleration_rad_s2 = 0.0;  // max |qdd|
    double peak_torque_nm = 0.0;            // max |applied actuator torque|
    double torque_limit_nm = 0.0;           // the actuator's peak torque (saturation)
    double saturated_fraction = 0.0;        // share of reports with |torque| >= 99.9 % of the limit
    double first_saturation_time_s = 0.0;   // the first such report (when saturated_fraction > 0)
};

struct ScenarioRealism {
    std::string scenario;
    double duration_s = 0.0;              // simulated time
    double report_rate_hz = 0.0;
    double wall_time_s = 0.0;             // simulation time on this machine
    double max_tracking_error_rad = 0.0;  // max |q - q_ref|
    std::size_t max_tracking_error_joint = 0;  // 0-based
    double max_tracking_error_time_s = 0.0;
    long integrator_steps = 0;
    std::vector<JointRealism> joints;
};

ScenarioRealism summarize_realism(const Scenario& scenario, const SimulationResult& result,
                                  double report_rate_hz);

}  // namespace estbench
