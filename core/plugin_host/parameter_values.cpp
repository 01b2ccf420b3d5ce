#include "plugin_host/parameter_values.hpp"

#include <charconv>
#include <cmath>

namespace estbench {

namespace {

// Shortest text that round-trips (std::to_chars), so that "0.01" stays "0.01" and 10 is "10".
std::string format_number(double value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    return std::string(text, result.ptr);
}

std::string known_names(const PluginInfo& plugin) {
    std::string names;
    for (const auto& p : plugin.parameters) names += (names.empty() ? "" : ", ") + p.name;
    return names.empty() ? "none" : names;
}

}  // namespace

std::vector<double> resolve_parameters(const PluginInfo& plugin,
                                       const std::map<std::string, double>& settings) {
    for (const auto& [name, value] : settings) {
        bool declared = false;
        for (const auto& p : plugin.parameters) declared = declared || p.name == name;
        if (!declared)
            throw ParameterError("plugin '" + plugin.id + "' has no parameter '" + name +
                                 "' (its parameters: " + known_names(plugin) + ")");
    }
    std::vector<double> values;
    for (const auto& p : plugin.parameters) {
        auto it = settings.find(p.name);
        const double value = it == settings.end() ? p.default_value : it->second;
        if (!(value >= p.min_value && value <= p.max_value))
            throw ParameterError("plugin '" + plugin.id + "': parameter '" + p.name + "' = " +
                                 format_number(value) + " is outside its range [" +
                                 format_number(p.min_value) + ", " + format_number(p.max_value) +
                                 "]" + (p.unit.empty() ? "" : " " + p.unit));
        values.push_back(value);
    }
    return values;
}

void parse_parameter_setting(const std::string& text, std::map<std::string, double>& settings) {
    const auto equals = text.find('=');
    if (equals == std::string::npos || equals == 0)
        throw ParameterError("parameter setting '" + text + "' is not of the form NAME=VALUE");
    const std::string name = text.substr(0, equals);
    const std::string value_text = text.substr(equals + 1);
    double value = 0.0;
    const char* begin = value_text.data();
    const char* end = begin + value_text.size();
    auto [ptr, error] = std::from_chars(begin, end, value);
    if (error != std::errc() || ptr != end || !std::isfinite(value))
        throw ParameterError("parameter setting '" + text + "': value '" + value_text +
                             "' is not a finite number");
    settings[name] = value;
}

std::string format_parameters(const PluginInfo& plugin, const std::vector<double>& values) {
    std::string text;
    for (std::size_t i = 0; i < plugin.parameters.size() && i < values.size(); ++i) {
        if (!text.empty()) text += ';';
        text += plugin.parameters[i].name + "=" + format_number(values[i]);
    }
    return text;
}

}  // namespace estbench
