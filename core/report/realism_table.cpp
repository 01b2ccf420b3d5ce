#include "report/realism_table.hpp"

#include <cstdio>

namespace estbench {

namespace {

constexpr double kDegPerRad = 57.29577951308232;

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string percent(double value, double limit) {
    return limit > 0.0 ? format("%.0f %%", 100.0 * value / limit) : std::string("–");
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
                     format("%.1f", joint.peak_speed_rad_s * kDegPerRad) + " | " +
                     format("%.0f", joint.speed_limit_rad_s * kDegPerRad) + " | " +
                     percent(joint.peak_speed_rad_s, joint.speed_limit_rad_s) + " | " +
                     format("%.0f", joint.peak_acceleration_rad_s2 * kDegPerRad) + " | " +
                     format("%.2f", joint.peak_torque_nm) + " | " +
                     format("%.1f", joint.torque_limit_nm) + " | " +
                     percent(joint.peak_torque_nm, joint.torque_limit_nm) + " | " +
                     format("%.1f %%", 100.0 * joint.saturated_fraction) + " |\n";
        }
    }
    table += "\n| scenario | duration (s) | max tracking error (mrad) | truth rate (Hz) | integrator steps "
             "| simulation time (s) | faster than real time |\n"
             "|---|---:|---:|---:|---:|---:|---:|\n";
    for (const ScenarioRealism& s : scenarios) {
        table += "| " + s.scenario + " | " + format("%.2f", s.duration_s) + " | " +
                 format("%.2f", 1000.0 * s.max_tracking_error_rad) + " | " +
                 format("%.0f", s.report_rate_hz) + " | " + std::to_string(s.integrator_steps) + " | " +
                 format("%.2f", s.wall_time_s) + " | " +
                 (s.wall_time_s > 0.0 ? format("%.1f ×", s.duration_s / s.wall_time_s) : std::string("–")) +
                 " |\n";
    }
    return table;
}

}  // namespace estbench
