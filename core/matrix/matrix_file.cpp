#include "matrix/matrix_file.hpp"

#include "hashing/sha256.hpp"
#include "matrix/yaml_fields.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace estbench {

namespace {

std::string read_file_bytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        std::error_code error;
        throw MatrixError(file.string() + ": cannot open the matrix file (resolved: " +
                          std::filesystem::absolute(file, error).lexically_normal().string() + ")");
    }
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

std::vector<std::filesystem::path> read_scenarios(const YamlPlace& list,
                                                  const std::filesystem::path& folder,
                                                  std::vector<std::string>& where) {
    list.require_sequence();
    if (list.node().size() == 0) list.fail("expected at least one scenario file");
    std::vector<std::filesystem::path> files;
    for (std::size_t i = 0; i < list.node().size(); ++i) {
        const YamlPlace item = list.element(i);
        std::filesystem::path path = item.as_string();
        if (path.is_relative()) path = folder / path;
        path = path.lexically_normal();
        if (std::find(files.begin(), files.end(), path) != files.end())
            item.fail("scenario file listed twice");
        files.push_back(path);
        where.push_back(item.where());
    }
    return files;
}

std::vector<double> read_rates(const YamlPlace& list) {
    list.require_sequence();
    if (list.node().size() == 0) list.fail("expected at least one sampling rate (Hz)");
    std::vector<double> rates;
    for (std::size_t i = 0; i < list.node().size(); ++i) {
        const YamlPlace item = list.element(i);
        const double rate = item.as_positive_number();
        if (std::find(rates.begin(), rates.end(), rate) != rates.end())
            item.fail("rate listed twice");
        rates.push_back(rate);
    }
    return rates;
}

std::vector<SensorModel> read_sensors(const YamlPlace& map) {
    if (!map.node().IsMap() || map.node().size() == 0)
        map.fail("expected a mapping of sensor names to sensor models");
    std::vector<SensorModel> sensors;
    for (const StrictNode::Entry& entry : map.entries()) {
        const std::string name = entry.name.as_identifier();
        // Errors in the model are MatrixErrors with their own line and key (sensors.name.key).
        SensorModel sensor = parse_sensor_model(entry.value);
        sensor.name = name;
        sensors.push_back(std::move(sensor));
    }
    return sensors;
}

std::vector<EstimatorSweep> read_estimators(const YamlPlace& list) {
    list.require_sequence();
    if (list.node().size() == 0) list.fail("expected at least one estimator configuration");
    std::vector<EstimatorSweep> estimators;
    for (std::size_t i = 0; i < list.node().size(); ++i) {
        const YamlPlace item = list.element(i);
        item.require_mapping({"plugin", "parameters"});
        EstimatorSweep sweep;
        sweep.plugin_id = item.required("plugin").as_identifier();
        sweep.where = item.where();
        const YamlPlace parameters = item.child("parameters");
        if (parameters.present()) {
            if (!parameters.node().IsMap())
                parameters.fail("expected a mapping of parameter names to a value or a list");
            std::set<std::string> names;
            for (const auto& entry : parameters.node()) {
                const YamlPlace name_place(list.file(), entry.first, parameters.key());
                const std::string name = name_place.as_identifier();
                if (!names.insert(name).second) name_place.fail("parameter '" + name + "' set twice");
                const YamlPlace values(list.file(), entry.second, parameters.key() + "." + name);
                EstimatorSweep::Parameter parameter{name, values.as_number_or_list()};
                for (std::size_t a = 0; a < parameter.values.size(); ++a)
                    for (std::size_t b = a + 1; b < parameter.values.size(); ++b)
                        if (parameter.values[a] == parameter.values[b])
                            values.fail("a value is listed twice in the sweep");
                sweep.parameters.push_back(std::move(parameter));
            }
        }
        estimators.push_back(std::move(sweep));
    }
    return estimators;
}

MatrixScoring read_scoring(const YamlPlace& place) {
    MatrixScoring scoring;
    if (!place.present()) return scoring;
    place.require_mapping({"warmup_s", "delay_search_min_s", "delay_search_max_s"});
    if (auto p = place.child("warmup_s"); p.present()) {
        scoring.warmup_s = p.as_finite_number();
        if (scoring.warmup_s < 0.0) p.fail("expected a warm-up >= 0 s");
    }
    if (auto p = place.child("delay_search_min_s"); p.present())
        scoring.delay_search_min_s = p.as_finite_number();
    if (auto p = place.child("delay_search_max_s"); p.present())
        scoring.delay_search_max_s = p.as_finite_number();
    if (!(scoring.delay_search_min_s < scoring.delay_search_max_s))
        place.fail("expected delay_search_min_s < delay_search_max_s");
    return scoring;
}

template <class T, class Read>
std::vector<T> read_filter(const YamlPlace& list, Read read) {
    list.require_sequence();
    std::vector<T> values;
    for (std::size_t i = 0; i < list.node().size(); ++i) values.push_back(read(list.element(i)));
    return values;
}

KeepRule read_keep(const YamlPlace& place) {
    KeepRule keep;
    keep.where = place.where();
    if (!place.present()) return keep;
    if (place.node().IsScalar() && place.node().Scalar() == "none") {
        keep.keep_nothing = true;
        return keep;
    }
    place.require_mapping({"scenarios", "rates_hz", "sensors", "seeds", "window_s"});
    if (auto p = place.child("scenarios"); p.present())
        keep.scenarios = read_filter<std::string>(p, [](const YamlPlace& e) { return e.as_identifier(); });
    if (auto p = place.child("rates_hz"); p.present())
        keep.rates_hz = read_filter<double>(p, [](const YamlPlace& e) { return e.as_positive_number(); });
    if (auto p = place.child("sensors"); p.present())
        keep.sensors = read_filter<std::string>(p, [](const YamlPlace& e) { return e.as_identifier(); });
    if (auto p = place.child("seeds"); p.present())
        keep.seeds = read_filter<std::uint64_t>(p, [](const YamlPlace& e) { return e.as_unsigned(); });
    if (auto p = place.child("window_s"); p.present()) {
        p.require_sequence();
        if (p.node().size() != 2) p.fail("expected [t_begin_s, t_end_s]");
        keep.window_begin_s = p.element(0).as_finite_number();
        keep.window_end_s = p.element(1).as_finite_number();
        if (!(keep.window_begin_s < keep.window_end_s)) p.fail("expected t_begin_s < t_end_s");
    }
    return keep;
}

// A sensor samples the truth at its report times unless it jitters or interpolates (see
// sensor_model.hpp); then every rate must divide the truth rate.
void check_rates_divide_truth(const Matrix& matrix, const YamlPlace& rates_place) {
    for (std::size_t i = 0; i < matrix.rates_hz.size(); ++i) {
        const double rate = matrix.rates_hz[i];
        const bool any_exact_sensor =
            std::any_of(matrix.sensors.begin(), matrix.sensors.end(), [rate](const SensorModel& s) {
                return s.samples_on_report_times() && s.applies_at(rate);
            });
        if (!any_exact_sensor) continue;
        const double ratio = matrix.truth_rate_hz / matrix.rates_hz[i];
        if (ratio < 1.0 - 1e-12 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
            std::ostringstream message;
            message << "rate " << matrix.rates_hz[i] << " Hz does not divide truth_rate_hz = "
                    << matrix.truth_rate_hz << " Hz (sensors without timestamp jitter sample "
                    << "the truth at its report times; set interpolate_truth or change the rate)";
            rates_place.element(i).fail(message.str());
        }
    }
}

// A sensor's declared rates (rates_hz) must name rates of the matrix; a sensor that applies to
// none of them would run nothing.
void check_sensor_rates(const Matrix& matrix) {
    for (const SensorModel& sensor : matrix.sensors) {
        if (sensor.rates_hz.empty()) continue;
        bool any = false;
        for (double rate : sensor.rates_hz) any = any || std::find(matrix.rates_hz.begin(), matrix.rates_hz.end(), rate) != matrix.rates_hz.end();
        if (!any)
            throw MatrixError(sensor.places.rates + ": none of the sensor's rates is in the matrix's rates_hz");
    }
}

}  // namespace

Matrix load_matrix(const std::filesystem::path& file) {
    const std::string bytes = read_file_bytes(file);
    const YAML::Node root = load_yaml_text(bytes, file, raise_matrix_error);
    const YamlPlace top(file, root, "");
    top.require_mapping({"name", "scenarios", "rates_hz", "sensors", "seeds", "estimators",
                         "truth_rate_hz", "scoring", "limits", "keep",
                         "tuning"});  // tuning: read by `estbench tune` (core/tuning)

    Matrix matrix;
    matrix.file = file;
    matrix.sha256 = sha256_hex(bytes);
    matrix.name = top.required("name").as_identifier();
    const std::filesystem::path folder = file.parent_path();
    matrix.scenario_files = read_scenarios(top.required("scenarios"), folder, matrix.scenario_where);
    const YamlPlace rates_place = top.required("rates_hz");
    matrix.rates_hz = read_rates(rates_place);
    matrix.sensors = read_sensors(top.required("sensors"));
    matrix.seeds = read_seed_list(top.required("seeds"));
    matrix.estimators = read_estimators(top.required("estimators"));
    if (auto p = top.child("truth_rate_hz"); p.present()) matrix.truth_rate_hz = p.as_positive_number();
    matrix.scoring = read_scoring(top.child("scoring"));
    if (auto limits = top.child("limits"); limits.present()) {
        limits.require_mapping({"timeout_s", "memory_mib", "cpu_time_s"});
        if (auto p = limits.child("timeout_s"); p.present()) matrix.timeout_s = p.as_positive_number();
        if (auto p = limits.child("memory_mib"); p.present()) matrix.memory_limit_mib = p.as_positive_number();
        if (auto p = limits.child("cpu_time_s"); p.present()) matrix.cpu_time_limit_s = p.as_positive_number();
    }
    matrix.keep = read_keep(top.child("keep"));
    check_rates_divide_truth(matrix, rates_place);
    check_sensor_rates(matrix);
    return matrix;
}

}  // namespace estbench
