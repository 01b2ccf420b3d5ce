// Search ranges that cannot pin a choice: a tuned value within a small margin of an end of its
// range widens that end (by the range's own span, on its own scale, never past the limit the
// plugin declares for the parameter) so that the objective can be searched again. A choice
// that stays at an end after the widenings allowed, or at the declared limit itself, is
// reported (`at_bound` in the tuned tables) with the reason.
#pragma once

#include "plugin_host/plugin_library.hpp"
#include "tuning/search_space.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace estbench {

// Within this fraction of the range's span (on its scale) of an end counts as at that end.
inline constexpr double kBoundMargin = 0.01;

struct PinnedBound {
    std::size_t dimension = 0;  // index into SearchSpace::dimensions
    bool high = false;          // the upper end (else the lower)
    bool at_limit = false;      // the end is the parameter's declared min or max: cannot widen
};

// The ends of `space` that `values` (every parameter, the plugin's order) sits at.
std::vector<PinnedBound> pinned_bounds(const SearchSpace& space, const std::vector<double>& values,
                                       const PluginInfo& plugin);

// `space` with every pinned end that is not at its limit moved out by the range's span (log:
// in decades), clamped to the parameter's [min_value, max_value]; nullopt when no end moves.
std::optional<SearchSpace> widened_space(const SearchSpace& space, const std::vector<PinnedBound>& pinned,
                                         const PluginInfo& plugin);

// "" when nothing is pinned; else e.g. "cutoff_hz=high (the declared limit)" or
// "q=low (still, after 2 widenings)" or "q=low (not widened: widen_bounds is 0)", one entry
// per pinned end, ';'-separated.
std::string at_bound_text(const SearchSpace& space, const std::vector<PinnedBound>& pinned,
                          std::size_t widenings);

}  // namespace estbench
