#include "matrix/expansion.hpp"

#include <algorithm>
#include <charconv>

namespace estbench {

namespace {
std::string rate_text(double rate_hz) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, rate_hz);
    return std::string(text, result.ptr);
}
}  // namespace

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
            for (std::size_t n = 0; n < matrix.sensors.size(); ++n) {
                if (!matrix.sensors[n].applies_at(matrix.rates_hz[r])) continue;  // skipped_combinations
                for (std::size_t k = 0; k < matrix.seeds.size(); ++k) cells.push_back({s, r, n, k});
            }
    return cells;
}

std::vector<std::string> skipped_combinations(const Matrix& matrix) {
    std::vector<std::string> notes;
    for (const SensorModel& sensor : matrix.sensors) {
        std::string skipped, declared;
        for (double rate : matrix.rates_hz)
            if (!sensor.applies_at(rate)) skipped += (skipped.empty() ? "" : ", ") + rate_text(rate);
        if (skipped.empty()) continue;
        for (double rate : sensor.rates_hz) declared += (declared.empty() ? "" : ", ") + rate_text(rate);
        notes.push_back("sensor '" + sensor.name + "' skipped at " + skipped + " Hz: it declares rates_hz [" +
                        declared + "] (" + sensor.places.rates + ")");
    }
    return notes;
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
