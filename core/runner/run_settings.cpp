#include "runner/run_settings.hpp"

#include "matrix/run_identity.hpp"
#include "report/number_text.hpp"
#include "runner/truth_cache.hpp"

#include <map>
#include <set>
#include <sstream>

namespace estbench {

std::string run_settings_text(const MatrixPlan& plan) {
    const Matrix& m = plan.matrix;
    std::string text;
    auto add = [&text](const std::string& key, const std::string& value) { text += key + "=" + value + "\n"; };
    add("limits.timeout_s", number_text(m.timeout_s));
    add("limits.memory_mib", number_text(m.memory_limit_mib));
    add("limits.cpu_time_s", m.cpu_time_limit_s ? number_text(*m.cpu_time_limit_s) : "none");
    add("keep.window_s", number_text(m.keep.window_begin_s) + "," + number_text(m.keep.window_end_s));
    add("scoring.warmup_s", number_text(m.scoring.warmup_s));
    add("scoring.delay_search_min_s", number_text(m.scoring.delay_search_min_s));
    add("scoring.delay_search_max_s", number_text(m.scoring.delay_search_max_s));
    add("truth_rate_hz", number_text(m.truth_rate_hz));
    add("truth_code_sha256", truth_code_version());
    for (const Scenario& s : plan.scenarios) add("scenario " + s.name + " content_hash", s.content_hash);
    std::set<std::string> seen;
    for (const ResolvedConfiguration& c : plan.configurations)
        if (seen.insert(c.plugin_id).second) {
            add("plugin " + c.plugin_id + " version", c.plugin_version);
            add("plugin " + c.plugin_id + " sha256", c.plugin_sha256.empty() ? "unknown" : c.plugin_sha256);
        }
    return text;
}

namespace {

// key -> value, and the keys in their first order.
std::map<std::string, std::string> settings_of(const std::string& text, std::vector<std::string>& order) {
    std::map<std::string, std::string> values;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        const auto equals = line.find('=');
        if (equals == std::string::npos) continue;
        const std::string key = line.substr(0, equals);
        if (values.emplace(key, line.substr(equals + 1)).second) order.push_back(key);
    }
    return values;
}

}  // namespace

std::vector<std::string> run_settings_changes(const std::string& before, const std::string& now) {
    std::vector<std::string> order;
    const auto old_values = settings_of(before, order);
    const auto new_values = settings_of(now, order);
    std::vector<std::string> changes;
    std::set<std::string> done;
    for (const std::string& key : order) {
        if (!done.insert(key).second) continue;
        const auto o = old_values.find(key);
        const auto n = new_values.find(key);
        const std::string old_text = o == old_values.end() ? "(none)" : o->second;
        const std::string new_text = n == new_values.end() ? "(none)" : n->second;
        if (old_text != new_text) changes.push_back(key + ": " + old_text + " -> " + new_text);
    }
    return changes;
}

}  // namespace estbench
