#include "scenario/limit_messages.hpp"

#include "scenario/scenario_angles.hpp"

#include <cstdio>

namespace estbench {

namespace {

std::string deg(double rad) {
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", radians_to_degrees(rad));
    return text;
}

}  // namespace

std::string describe_limit_excesses(const RobotDescription& robot, const std::vector<JointLimitExcess>& excesses) {
    std::string text;
    for (const JointLimitExcess& e : excesses) {
        if (!text.empty()) text += "; ";
        text += "joint " + std::to_string(e.joint + 1) + " (" + robot.joints[e.joint].name + ") would peak at ";
        std::string parts;
        if (e.over_speed) parts = deg(e.peak_speed_rad_s) + " °/s (limit " + deg(e.speed_limit_rad_s) + " °/s)";
        if (e.over_acceleration)
            parts += std::string(parts.empty() ? "" : " and ") + deg(e.peak_acceleration_rad_s2) + " °/s² (limit " +
                     deg(e.acceleration_limit_rad_s2) + " °/s², acceleration_limit_deg_s2)";
        text += parts;
    }
    return text;
}

}  // namespace estbench
