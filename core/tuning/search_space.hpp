// A plugin's search space: the parameters a tuner varies (declared by the plugin through ABI
// 1.1 tuning ranges, or given by the matrix's tuning section), each mapped from the unit
// interval the optimizer works on, and the values of the others (default or fixed).
#pragma once

#include "plugin_host/plugin_library.hpp"
#include "tuning/tuning_spec.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace estbench {

struct SearchDimension {
    std::string name;
    std::size_t parameter = 0;  // index in the plugin's declared order
    SearchRange range;
    bool from_matrix = false;   // the matrix's override, not the plugin's declaration
};

struct SearchSpace {
    std::string plugin_id;
    std::vector<double> base_values;  // every parameter: default, or the matrix's fixed value
    std::vector<SearchDimension> dimensions;

    std::size_t size() const { return dimensions.size(); }
    // The plugin's parameter values at a point u of [0, 1]^size(): linear low + u (high - low),
    // log 10^(log10 low + u (log10 high - log10 low)), integer the linear value rounded.
    std::vector<double> values_at(const std::vector<double>& unit_point) const;
    // "q=log[1e-06,1000];r=fixed" -- for the history and the docs.
    std::string description() const;
};

// The ranges a plugin declares (ABI 1.1 descriptor `tuning`), one per parameter: fixed for a
// 1.0 plugin, a NULL table, or an entry that is not a valid range inside the parameter's
// [min_value, max_value] (low < high; low > 0 on a log scale).
std::vector<SearchRange> declared_ranges(const PluginLibrary& library);

// `declared` ranges (one per parameter, or empty: none), replaced or extended by `override`
// (may be null). Throws MatrixError naming the override's place for an unknown parameter or a
// range outside [min_value, max_value].
SearchSpace make_search_space(const PluginInfo& plugin, const std::vector<SearchRange>& declared,
                              const TuningOverride* override);

}  // namespace estbench
