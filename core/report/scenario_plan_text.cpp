#include "report/scenario_plan_text.hpp"

#include "report/number_text.hpp"

namespace estbench {

namespace {

std::string degrees_list(const std::vector<double>& rad, const char* pattern) {
    std::string text;
    for (std::size_t j = 0; j < rad.size(); ++j) text += (j ? ", " : "") + printf_text(pattern, rad[j] * kDegreesPerRadian);
    return text;
}

std::string speeds_list(const ScenarioSegment& s, const RobotDescription& robot) {
    std::string text;
    for (std::size_t j = 0; j < s.peak_speed_rad_s.size(); ++j) {
        const double limit = j < robot.joints.size() ? robot.joints[j].velocity_limit_rad_s : 0.0;
        text += (j ? ", " : "") + printf_text("%.1f", s.peak_speed_rad_s[j] * kDegreesPerRadian);
        if (limit > 0.0) text += printf_text(" (%.0f %%)", 100.0 * s.peak_speed_rad_s[j] / limit);
    }
    return text;
}

}  // namespace

std::string scenario_plan_markdown(const Scenario& scenario) {
    std::string text = "scenario " + scenario.name + " (" + scenario.file.string() + "): " +
                       printf_text("%.2f", scenario.duration_s) + " s, " + std::to_string(scenario.segments.size()) +
                       " segments" + (scenario.realism.allow_unrealistic ? ", allow_unrealistic: true" : "") + "\n\n";
    text += "| # | segment | kind | place | start (s) | duration (s) | end q (°) | peak \\|qd\\| (°/s, of limit) "
            "| peak \\|qdd\\| (°/s²) |\n|---:|---|---|---|---:|---:|---|---|---|\n";
    for (std::size_t i = 0; i < scenario.segments.size(); ++i) {
        const ScenarioSegment& s = scenario.segments[i];
        text += "| " + std::to_string(i + 1) + " | " + s.name + " | " + s.kind + " | " + s.where + " | " +
                printf_text("%.3f", s.start_s) + " | " + printf_text("%.3f", s.duration_s) + " | " +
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
        text += "| " + s.name + " | " + s.kind + " | " + printf_text("%.4f", s.curve->length_m()) + " | " +
                std::to_string(s.knots) + " | " + printf_text("%.2f", s.largest_knot_step_rad * kDegreesPerRadian) + " | " +
                printf_text("%.3f", ramp_s) + " | " + printf_text("%.3f", s.duration_s - 2.0 * ramp_s) + " |\n";
    }
    return text;
}

}  // namespace estbench
