#include "tuning/tuning_spec.hpp"

#include "matrix/yaml_fields.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace estbench {

std::string_view search_scale_name(SearchScale scale) {
    switch (scale) {
    case SearchScale::fixed: return "fixed";
    case SearchScale::linear: return "linear";
    case SearchScale::log: return "log";
    case SearchScale::integer: return "integer";
    }
    return "fixed";
}

std::string_view tuning_metric_name(TuningMetric metric) {
    switch (metric) {
    case TuningMetric::vel_rmse: return "vel_rmse";
    case TuningMetric::vel_nrmse: return "vel_nrmse";
    case TuningMetric::acc_rmse: return "acc_rmse";
    case TuningMetric::acc_nrmse: return "acc_nrmse";
    }
    return "vel_rmse";
}

std::string_view scenario_mean_name(ScenarioMean mean) {
    return mean == ScenarioMean::geometric ? "geometric" : "arithmetic";
}

const TuningOverride* TuningSpec::override_for(const std::string& plugin_id) const {
    for (const TuningOverride& o : overrides)
        if (o.plugin_id == plugin_id) return &o;
    return nullptr;
}

namespace {

SearchScale read_scale(const YamlPlace& place) {
    const std::string text = place.as_string();
    if (text == "linear") return SearchScale::linear;
    if (text == "log") return SearchScale::log;
    if (text == "integer") return SearchScale::integer;
    if (text == "fixed") return SearchScale::fixed;
    place.fail("expected one of: linear, log, integer, fixed; got '" + text + "'");
}

SearchRange read_range(const YamlPlace& place) {
    place.require_mapping({"low", "high", "scale"});
    SearchRange range;
    range.scale = place.child("scale").present() ? read_scale(place.child("scale")) : SearchScale::linear;
    if (range.scale == SearchScale::fixed) return range;
    range.low = place.required("low").as_finite_number();
    range.high = place.required("high").as_finite_number();
    if (!(range.low < range.high)) place.fail("expected low < high");
    if (range.scale == SearchScale::log && !(range.low > 0.0))
        place.child("low").fail("expected low > 0 for a log scale");
    if (range.scale == SearchScale::integer && std::floor(range.high) < std::ceil(range.low))
        place.fail("expected at least one integer in [low, high]");
    return range;
}

TuningOverride read_override(const YamlPlace& place, const std::string& plugin_id) {
    place.require_mapping({"search", "fixed"});
    TuningOverride o;
    o.plugin_id = plugin_id;
    o.where = place.where();
    std::set<std::string> names;
    if (auto search = place.child("search"); search.present()) {
        if (!search.node().IsMap()) search.fail("expected a mapping of parameter names to ranges");
        for (const auto& entry : search.node()) {
            const YamlPlace name_place(place.file(), entry.first, search.key());
            const std::string name = name_place.as_identifier();
            if (!names.insert(name).second) name_place.fail("parameter '" + name + "' given twice");
            const YamlPlace range_place(place.file(), entry.second, search.key() + "." + name);
            o.search.push_back({name, read_range(range_place), range_place.where()});
        }
    }
    if (auto fixed = place.child("fixed"); fixed.present()) {
        if (!fixed.node().IsMap()) fixed.fail("expected a mapping of parameter names to values");
        for (const auto& entry : fixed.node()) {
            const YamlPlace name_place(place.file(), entry.first, fixed.key());
            const std::string name = name_place.as_identifier();
            if (!names.insert(name).second)
                name_place.fail("parameter '" + name + "' is both searched and fixed, or given twice");
            const YamlPlace value_place(place.file(), entry.second, fixed.key() + "." + name);
            o.fixed.push_back({name, value_place.as_finite_number(), value_place.where()});
        }
    }
    return o;
}

TuningMetric read_metric(const YamlPlace& place) {
    const std::string text = place.as_string();
    for (TuningMetric m : {TuningMetric::vel_rmse, TuningMetric::vel_nrmse, TuningMetric::acc_rmse,
                           TuningMetric::acc_nrmse})
        if (text == tuning_metric_name(m)) return m;
    place.fail("expected one of: vel_rmse, vel_nrmse, acc_rmse, acc_nrmse; got '" + text + "'");
}

void read_flag(const YamlPlace& place, bool& flag) {
    if (!place.present()) return;
    const std::string text = place.as_string();
    if (text != "true" && text != "false") place.fail("expected true or false");
    flag = text == "true";
}

}  // namespace

TuningSpec load_tuning_spec(const Matrix& matrix) {
    TuningSpec spec;
    for (const EstimatorSweep& sweep : matrix.estimators)
        if (std::find(spec.plugins.begin(), spec.plugins.end(), sweep.plugin_id) == spec.plugins.end())
            spec.plugins.push_back(sweep.plugin_id);

    YAML::Node root;
    try {
        root = YAML::LoadFile(matrix.file.string());
    } catch (const YAML::Exception& e) {
        throw MatrixError(matrix.file.string() + ":" + std::to_string(e.mark.line + 1) +
                          ": not valid YAML: " + e.msg);
    }
    const YamlPlace top(matrix.file, root, "");
    const YamlPlace place = top.child("tuning");
    spec.present = place.present();
    if (spec.present) {
        place.require_mapping({"training_seeds", "held_out_seeds", "objective", "across_scenarios", "budget",
                               "widen_bounds", "leave_one_scenario_out", "leave_one_sensor_out",
                               "leave_one_rate_out", "estimators"});
        if (auto p = place.child("training_seeds"); p.present()) spec.training_seeds = read_seed_list(p);
        if (auto p = place.child("held_out_seeds"); p.present()) spec.held_out_seeds = read_seed_list(p);
        if (auto p = place.child("objective"); p.present()) spec.metric = read_metric(p);
        if (auto p = place.child("budget"); p.present()) {
            p.require_mapping({"global_evaluations", "local_evaluations"});
            if (auto g = p.child("global_evaluations"); g.present()) {
                spec.budget.global_evaluations = g.as_unsigned();
                if (spec.budget.global_evaluations < 1 || spec.budget.global_evaluations > 100000)
                    g.fail("expected 1 to 100000 evaluations");
            }
            if (auto l = p.child("local_evaluations"); l.present()) {
                spec.budget.local_evaluations = l.as_unsigned();
                if (spec.budget.local_evaluations > 100000) l.fail("expected at most 100000 evaluations");
            }
        }
        if (auto p = place.child("across_scenarios"); p.present()) {
            const std::string text = p.as_string();
            if (text != "geometric" && text != "arithmetic")
                p.fail("expected geometric or arithmetic; got '" + text + "'");
            spec.scenario_mean = text == "geometric" ? ScenarioMean::geometric : ScenarioMean::arithmetic;
        }
        if (auto p = place.child("widen_bounds"); p.present()) {
            spec.max_widenings = p.as_unsigned();
            if (spec.max_widenings > 10) p.fail("expected 0 to 10 widenings");
        }
        read_flag(place.child("leave_one_scenario_out"), spec.leave_one_scenario_out);
        read_flag(place.child("leave_one_sensor_out"), spec.leave_one_sensor_out);
        read_flag(place.child("leave_one_rate_out"), spec.leave_one_rate_out);
        if (auto p = place.child("estimators"); p.present()) {
            if (!p.node().IsMap()) p.fail("expected a mapping of plugin ids to {search, fixed}");
            for (const auto& entry : p.node()) {
                const YamlPlace id_place(matrix.file, entry.first, p.key());
                const std::string id = id_place.as_identifier();
                if (spec.override_for(id)) id_place.fail("plugin '" + id + "' given twice");
                const YamlPlace body(matrix.file, entry.second, p.key() + "." + id);
                spec.overrides.push_back(body.present() ? read_override(body, id)
                                                        : TuningOverride{id, {}, {}, body.where()});
                if (std::find(spec.plugins.begin(), spec.plugins.end(), id) == spec.plugins.end())
                    spec.plugins.push_back(id);
            }
        }
    }
    if (spec.training_seeds.empty()) {
        const std::size_t n = std::max<std::size_t>(1, matrix.seeds.size() / 3);
        spec.training_seeds.assign(matrix.seeds.begin(), matrix.seeds.begin() + std::min(n, matrix.seeds.size()));
    }
    if (spec.held_out_seeds.empty())
        for (std::uint64_t seed : matrix.seeds)
            if (std::find(spec.training_seeds.begin(), spec.training_seeds.end(), seed) ==
                spec.training_seeds.end())
                spec.held_out_seeds.push_back(seed);
    const std::string where = spec.present ? place.where() : matrix.file.string() + ": seeds";
    for (std::uint64_t seed : spec.held_out_seeds)
        if (std::find(spec.training_seeds.begin(), spec.training_seeds.end(), seed) !=
            spec.training_seeds.end())
            throw MatrixError(where + ": seed " + std::to_string(seed) +
                              " is both a training seed and a held-out seed; they must be disjoint");
    if (spec.held_out_seeds.empty())
        throw MatrixError(where + ": no held-out seeds (every seed of the matrix is a training "
                          "seed); list tuning.held_out_seeds or more seeds");
    return spec;
}

}  // namespace estbench
