#include "report/realism_table.hpp"

#include "report/number_text.hpp"

namespace estbench {

namespace {

std::string percent(double value, double limit) {
    return limit > 0.0 ? printf_text("%.0f %%", 100.0 * value / limit) : std::string("–");
}

}  // namespace

std::string realism_markdown_table(const std::vector<ScenarioRealism>& scenarios) {
    std::string table =
        "| scenario | joint | peak speed (°/s) | speed limit (°/s) | of limit | peak accel. (°/s²) "
        "| peak torque (N·m) | actuator peak (N·m) | of peak | time saturated |\n"
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const ScenarioRealism& s : scenarios) {
        for (std::size_t j = 0; j < s.joints.size(); ++j) {
            const JointRealism& joint = s.joints[j];
            table += "| " + s.scenario + " | " + std::to_string(j + 1) + " | " +
                     printf_text("%.1f", joint.peak_speed_rad_s * kDegreesPerRadian) + " | " +
                     printf_text("%.0f", joint.speed_limit_rad_s * kDegreesPerRadian) + " | " +
                     percent(joint.peak_speed_rad_s, joint.speed_limit_rad_s) + " | " +
                     printf_text("%.0f", joint.peak_acceleration_rad_s2 * kDegreesPerRadian) + " | " +
                     printf_text("%.2f", joint.peak_torque_nm) + " | " +
                     printf_text("%.1f", joint.torque_limit_nm) + " | " +
                     percent(joint.peak_torque_nm, joint.torque_limit_nm) + " | " +
                     printf_text("%.1f %%", 100.0 * joint.saturated_fraction) + " |\n";
        }
    }
    table += "\n| scenario | duration (s) | max tracking error (mrad) | truth rate (Hz) | integrator steps "
             "| simulation time (s) | faster than real time |\n"
             "|---|---:|---:|---:|---:|---:|---:|\n";
    for (const ScenarioRealism& s : scenarios) {
        table += "| " + s.scenario + " | " + printf_text("%.2f", s.duration_s) + " | " +
                 printf_text("%.2f", 1000.0 * s.max_tracking_error_rad) + " | " +
                 printf_text("%.0f", s.report_rate_hz) + " | " + std::to_string(s.integrator_steps) + " | " +
                 printf_text("%.2f", s.wall_time_s) + " | " +
                 (s.wall_time_s > 0.0 ? printf_text("%.1f ×", s.duration_s / s.wall_time_s) : std::string("–")) +
                 " |\n";
    }
    return table;
}

}  // namespace estbench
