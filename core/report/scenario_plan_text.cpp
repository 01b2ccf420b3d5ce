#include "report/scenario_plan_text.hpp"

#include <cstdio>

namespace estbench {

namespace {

constexpr double kDegPerRad = 57.29577951308232;

std::string format(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

std::string degrees_list(const std::vector<double>& rad, const char* pattern) {
    std::string text;
    for (std::size_t j = 0; j < rad.size(); ++j) text += (j ? ", " : "") + format(pattern, rad[j] * kDegPerRad);
    return text;
}

std::string speeds_list(const ScenarioSegment& s, const RobotDescription& robot) {
    std::string text;
    for (std::size_t j = 0; j < s.peak_speed_rad_s.size(); ++j) {
        const double limit = j < robot.joints.size() ? robot.joints[j].velocity_limit_rad_s : 0.0;
        text += (j ? ", " : "") + format("%.1f", s.peak_speed_rad_s[j] * kDegPerRad);
        if (limit > 0.0) text += format(" (%.0f %%)", 100.0 * s.peak_speed_rad_s[j] / limit);
    }
    return text;
}

}  // namespace

std::string scenario_plan_markdown(const Scenario& scenario) {
    std::string text = "scenario " + scenario.name + " (" + scenario.file.string() + "): " +
                       format("%.2f", scenario.duration_s) + " s, " + std::to_string(scenario.segments.size()) +
                       " segments" + (scenario.realism.allow_unrealistic ? ", allow_unrealistic: true" : "") + "\n\n";
    text += "| # | segment | kind | place | start (s) | duration (s) | end q (°) | peak \\|qd\\| (°/s, of limit) "
            "| peak \\|qdd\\| (°/s²) |\n|---:|---|---|---|---:|---:|---|---|---|\n";
    for (std::size_t i = 0; i < scenario.segments.size(); ++i) {
        const ScenarioSegment& s = scenario.segments[i];
        text += "| " + std::to_string(i + 1) + " | " + s.name + " | " + s.kind + " | " + s.where + " | " +
                format("%.3f", s.start_s) + " | " + format("%.3f", s.duration_s) + " | " +
                degrees_list(s.end_q_rad, "%.2f") + " | " + speeds_list(s, scenario.robot) + " | " +
                degrees_list(s.peak_acceleration_rad_s2, "%.0f") + " |\n";
    }
    bool header = false;
    for (const ScenarioSegment& s : scenario.segments) {
        if (!s.curve || !s.path) continue;
        if (!header) {
            text += "\n| path | kind | length (m) | IK knots | largest knot step (°) | ramp (s) | cruise (s) |\n"
                    "|---|---|---:|---:|---:|---:|---:|\n";
            header = true;
        }
        const double ramp_s = s.path->time_law().ramp_s();
        text += "| " + s.name + " | " + s.kind + " | " + format("%.4f", s.curve->length_m()) + " | " +
                std::to_string(s.knots) + " | " + format("%.2f", s.largest_knot_step_rad * kDegPerRad) + " | " +
                format("%.3f", ramp_s) + " | " + format("%.3f", s.duration_s - 2.0 * ramp_s) + " |\n";
    }
    return text;
}

}  // namespace estbench
