#include "matrix/expansion.hpp"

#include <algorithm>

namespace estbench {

std::vector<EstimatorConfiguration> expand_estimators(const Matrix& matrix) {
    std::vector<EstimatorConfiguration> configurations;
    for (const EstimatorSweep& sweep : matrix.estimators) {
        std::size_t combinations = 1;
        for (const auto& parameter : sweep.parameters) combinations *= parameter.values.size();
        for (std::size_t c = 0; c < combinations; ++c) {
            // c in mixed radix: the last parameter is the fastest digit.
            EstimatorConfiguration configuration{sweep.plugin_id, {}, sweep.where};
            configuration.settings.resize(sweep.parameters.size());
            std::size_t rest = c;
            for (std::size_t p = sweep.parameters.size(); p-- > 0;) {
                const auto& values = sweep.parameters[p].values;
                configuration.settings[p] = {sweep.parameters[p].name, values[rest % values.size()]};
                rest /= values.size();
            }
            configurations.push_back(std::move(configuration));
        }
    }
    return configurations;
}

std::vector<CellKey> expand_cells(const Matrix& matrix) {
    std::vector<CellKey> cells;
    for (std::size_t s = 0; s < matrix.scenario_files.size(); ++s)
        for (std::size_t r = 0; r < matrix.rates_hz.size(); ++r)
            for (std::size_t n = 0; n < matrix.sensors.size(); ++n)
                for (std::size_t k = 0; k < matrix.seeds.size(); ++k) cells.push_back({s, r, n, k});
    return cells;
}

namespace {
template <class T>
bool matches(const std::optional<std::vector<T>>& filter, const T& value) {
    return !filter || std::find(filter->begin(), filter->end(), value) != filter->end();
}
}  // namespace

bool keeps_estimates(const KeepRule& keep, const std::string& scenario_name, double rate_hz,
                     const std::string& sensor_name, std::uint64_t seed) {
    if (keep.keep_nothing) return false;
    return matches(keep.scenarios, scenario_name) && matches(keep.rates_hz, rate_hz) &&
           matches(keep.sensors, sensor_name) && matches(keep.seeds, seed);
}

}  // namespace estbench
