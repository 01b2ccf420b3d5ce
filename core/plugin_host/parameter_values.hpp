// Turns user-given parameter settings (NAME=VALUE) into the value vector a plugin is created
// with: defaults filled in, unknown names and out-of-range values rejected with a clear message.
#pragma once

#include "plugin_host/plugin_library.hpp"

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace estbench {

// Thrown for a bad parameter setting; what() names the plugin, the parameter and the problem.
class ParameterError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Values in the plugin's declared order. Throws ParameterError.
std::vector<double> resolve_parameters(const PluginInfo& plugin,
                                       const std::map<std::string, double>& settings);

// Parses "NAME=VALUE" into settings (a repeated name takes the last value). Throws ParameterError.
void parse_parameter_setting(const std::string& text, std::map<std::string, double>& settings);

// "name=value;name=value" in declared order: a canonical text for a configuration.
std::string format_parameters(const PluginInfo& plugin, const std::vector<double>& values);

}  // namespace estbench
