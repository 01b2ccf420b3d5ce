#include "tuning/search_space.hpp"

#include "matrix/yaml_fields.hpp"
#include "report/number_text.hpp"

#include <algorithm>
#include <cmath>

namespace estbench {

std::vector<double> SearchSpace::values_at(const std::vector<double>& unit_point) const {
    std::vector<double> values = base_values;
    for (std::size_t d = 0; d < dimensions.size(); ++d) {
        const SearchRange& r = dimensions[d].range;
        const double u = std::clamp(unit_point[d], 0.0, 1.0);
        double v = 0.0;
        switch (r.scale) {
        case SearchScale::log: {
            const double a = std::log10(r.low), b = std::log10(r.high);
            v = std::pow(10.0, a + u * (b - a));
            break;
        }
        case SearchScale::integer:
            v = std::clamp(std::round(r.low + u * (r.high - r.low)), std::ceil(r.low), std::floor(r.high));
            break;
        case SearchScale::linear:
        case SearchScale::fixed:
            v = r.low + u * (r.high - r.low);
            break;
        }
        values[dimensions[d].parameter] = std::clamp(v, r.low, r.high);
    }
    return values;
}

std::string SearchSpace::description() const {
    std::string text;
    for (const SearchDimension& d : dimensions)
        text += (text.empty() ? "" : ";") + d.name + "=" + std::string(search_scale_name(d.range.scale)) +
                "[" + number_text(d.range.low) + "," + number_text(d.range.high) + "]";
    return text.empty() ? "none" : text;
}

namespace {

std::size_t parameter_index(const PluginInfo& plugin, const std::string& name, const std::string& where) {
    for (std::size_t i = 0; i < plugin.parameters.size(); ++i)
        if (plugin.parameters[i].name == name) return i;
    std::string names;
    for (const auto& p : plugin.parameters) names += (names.empty() ? "" : ", ") + p.name;
    throw MatrixError(where + ": plugin '" + plugin.id + "' has no parameter '" + name +
                      "' (its parameters: " + (names.empty() ? "none" : names) + ")");
}

}  // namespace

SearchSpace make_search_space(const PluginInfo& plugin, const std::vector<SearchRange>& declared,
                              const TuningOverride* override) {
    SearchSpace space;
    space.plugin_id = plugin.id;
    std::vector<SearchRange> ranges;
    std::vector<bool> from_matrix(plugin.parameters.size(), false);
    for (std::size_t i = 0; i < plugin.parameters.size(); ++i) {
        space.base_values.push_back(plugin.parameters[i].default_value);
        ranges.push_back(i < declared.size() ? declared[i] : SearchRange{});
    }
    if (override) {
        for (const TuningOverride::Range& r : override->search) {
            const std::size_t i = parameter_index(plugin, r.parameter, r.where);
            const ParameterInfo& p = plugin.parameters[i];
            if (r.range.scale != SearchScale::fixed &&
                (r.range.low < p.min_value || r.range.high > p.max_value))
                throw MatrixError(r.where + ": range [" + number_text(r.range.low) + ", " +
                                  number_text(r.range.high) + "] is outside parameter '" + p.name +
                                  "''s [" + number_text(p.min_value) + ", " + number_text(p.max_value) + "]");
            ranges[i] = r.range;
            from_matrix[i] = true;
        }
        for (const TuningOverride::Fixed& f : override->fixed) {
            const std::size_t i = parameter_index(plugin, f.parameter, f.where);
            const ParameterInfo& p = plugin.parameters[i];
            if (!(f.value >= p.min_value && f.value <= p.max_value))
                throw MatrixError(f.where + ": " + number_text(f.value) + " is outside parameter '" +
                                  p.name + "''s [" + number_text(p.min_value) + ", " +
                                  number_text(p.max_value) + "]");
            space.base_values[i] = f.value;
            ranges[i] = SearchRange{};
        }
    }
    for (std::size_t i = 0; i < ranges.size(); ++i)
        if (ranges[i].scale != SearchScale::fixed)
            space.dimensions.push_back({plugin.parameters[i].name, i, ranges[i], from_matrix[i]});
    return space;
}

}  // namespace estbench
