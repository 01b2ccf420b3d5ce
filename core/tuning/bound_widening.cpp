#include "tuning/bound_widening.hpp"

#include <algorithm>
#include <cmath>

namespace estbench {

namespace {

// A value's position on the range's scale, and the range's span on it.
double scaled(const SearchRange& r, double v) { return r.scale == SearchScale::log ? std::log10(v) : v; }

double unscaled(const SearchRange& r, double s) { return r.scale == SearchScale::log ? std::pow(10.0, s) : s; }

}  // namespace

std::vector<PinnedBound> pinned_bounds(const SearchSpace& space, const std::vector<double>& values,
                                       const PluginInfo& plugin) {
    std::vector<PinnedBound> pinned;
    for (std::size_t d = 0; d < space.dimensions.size(); ++d) {
        const SearchDimension& dim = space.dimensions[d];
        const SearchRange& r = dim.range;
        const ParameterInfo& p = plugin.parameters[dim.parameter];
        const double v = values[dim.parameter];
        bool low = false, high = false;
        if (r.scale == SearchScale::integer) {
            low = v <= std::ceil(r.low);
            high = v >= std::floor(r.high);
        } else {
            const double margin = kBoundMargin * (scaled(r, r.high) - scaled(r, r.low));
            low = scaled(r, v) - scaled(r, r.low) <= margin;
            high = scaled(r, r.high) - scaled(r, v) <= margin;
        }
        if (low && high) continue;  // a range too narrow to say (an integer range of one value)
        if (low) pinned.push_back({d, false, r.low <= p.min_value});
        if (high) pinned.push_back({d, true, r.high >= p.max_value});
    }
    return pinned;
}

std::optional<SearchSpace> widened_space(const SearchSpace& space, const std::vector<PinnedBound>& pinned,
                                         const PluginInfo& plugin) {
    SearchSpace out = space;
    bool moved = false;
    for (const PinnedBound& b : pinned) {
        if (b.at_limit) continue;
        SearchDimension& dim = out.dimensions[b.dimension];
        SearchRange& r = dim.range;
        const ParameterInfo& p = plugin.parameters[dim.parameter];
        const double span = scaled(r, r.high) - scaled(r, r.low);
        if (b.high) {
            double high = std::min(unscaled(r, scaled(r, r.high) + span), p.max_value);
            if (r.scale == SearchScale::integer) high = std::floor(high);
            moved = moved || high > r.high;
            r.high = std::max(r.high, high);
        } else {
            double low = unscaled(r, scaled(r, r.low) - span);
            // A log scale needs low > 0: a declared minimum of 0 is never reached.
            low = r.scale == SearchScale::log && p.min_value <= 0.0 ? low : std::max(low, p.min_value);
            if (r.scale == SearchScale::integer) low = std::ceil(low);
            moved = moved || low < r.low;
            r.low = std::min(r.low, low);
        }
    }
    if (!moved) return std::nullopt;
    return out;
}

std::string at_bound_text(const SearchSpace& space, const std::vector<PinnedBound>& pinned,
                          std::size_t widenings) {
    std::string text;
    for (const PinnedBound& b : pinned) {
        text += (text.empty() ? "" : ";") + space.dimensions[b.dimension].name + (b.high ? "=high" : "=low");
        if (b.at_limit)
            text += " (the declared limit)";
        else if (widenings == 0)
            text += " (not widened: widen_bounds is 0)";
        else
            text += " (still, after " + std::to_string(widenings) + " widening" + (widenings == 1 ? ")" : "s)");
    }
    return text;
}

}  // namespace estbench
