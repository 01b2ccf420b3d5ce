#include "report/provenance_json.hpp"

#include "report/atomic_file.hpp"
#include "report/number_text.hpp"

#include <cstdio>

namespace estbench {

namespace {

std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (unsigned char c : text) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20) {
                    char escape[8];
                    std::snprintf(escape, sizeof escape, "\\u%04x", c);
                    out += escape;
                } else {
                    out += static_cast<char>(c);
                }
        }
    }
    return out + "\"";
}

class JsonObject {
public:
    explicit JsonObject(int indent) : indent_(indent) {}
    void raw(const std::string& key, const std::string& json) {
        text_ += (text_.empty() ? "" : ",\n") + pad(indent_ + 2) + quoted(key) + ": " + json;
    }
    void text(const std::string& key, const std::string& value) { raw(key, quoted(value)); }
    void number(const std::string& key, double value) { raw(key, number_text(value)); }
    void count(const std::string& key, std::size_t value) { raw(key, std::to_string(value)); }
    std::string str() const { return "{\n" + text_ + "\n" + pad(indent_) + "}"; }

    static std::string pad(int n) { return std::string(static_cast<std::size_t>(n), ' '); }

private:
    int indent_;
    std::string text_;
};

std::string array(const std::vector<std::string>& items_json, int indent) {
    if (items_json.empty()) return "[]";
    std::string out = "[\n";
    for (std::size_t i = 0; i < items_json.size(); ++i)
        out += JsonObject::pad(indent + 2) + items_json[i] + (i + 1 < items_json.size() ? ",\n" : "\n");
    return out + JsonObject::pad(indent) + "]";
}

std::string text_array(const std::vector<std::string>& items, int indent) {
    std::vector<std::string> json;
    for (const auto& item : items) json.push_back(quoted(item));
    return array(json, indent);
}

}  // namespace

std::string provenance_json_text(const Provenance& p) {
    JsonObject top(0);
    top.text("tool", "estbench");
    top.text("estbench_version", p.estbench_version);
    top.text("git_commit", p.git_commit);
    top.text("git_state", p.git_state);
    top.text("command_line", p.command_line);
    top.text("date_utc", p.date_utc);
    JsonObject host(2);
    host.text("name", p.host_name);
    host.text("cpu", p.host_cpu);
    host.count("logical_cpus", p.host_logical_cpus);
    top.raw("host", host.str());
    top.text("compiler", p.compiler);
    top.text("build_type", p.build_type);
    JsonObject matrix(2);
    matrix.text("file", p.matrix_file);
    matrix.text("sha256", p.matrix_sha256);
    matrix.text("shard", p.shard);
    matrix.number("truth_rate_hz", p.truth_rate_hz);
    top.raw("matrix", matrix.str());
    top.count("jobs", p.jobs);
    std::vector<std::string> plugins;
    for (const auto& plugin : p.plugins) {
        JsonObject o(4);
        o.text("id", plugin.id);
        o.text("version", plugin.version);
        o.text("file", plugin.file);
        o.text("sha256", plugin.sha256);
        plugins.push_back(o.str());
    }
    top.raw("plugins", array(plugins, 2));
    std::vector<std::string> scenarios;
    for (const auto& scenario : p.scenarios) {
        JsonObject o(4);
        o.text("name", scenario.name);
        o.text("file", scenario.file);
        o.text("content_hash", scenario.content_hash);
        o.raw("allow_unrealistic", scenario.allow_unrealistic ? "true" : "false");
        scenarios.push_back(o.str());
    }
    top.raw("scenarios", array(scenarios, 2));
    JsonObject runs(2);
    runs.count("planned", p.runs_planned);
    runs.count("missing", p.runs_missing);
    for (const auto& [status, n] : p.runs_by_status) runs.count(status, n);
    top.raw("runs", runs.str());
    top.number("wall_time_s", p.wall_time_s);
    JsonObject timing(2);
    timing.raw("host_dependent_columns", text_array(p.host_dependent_columns, 4));
    timing.number("clock_overhead_ns_per_update", p.clock_overhead_ns);
    timing.text("note",
                "CPU cost columns (ns_*) are measured on this host inside worker processes that "
                "share its cores; they differ between runs and compare only within one run "
                "folder. Each timed update includes about clock_overhead_ns_per_update of the clock's own "
                "cost (divide by the joint count for a joint-sample). Every other column depends "
                "only on the inputs and seeds.");
    top.raw("timing", timing.str());
    if (!p.merged_from.empty()) {
        top.raw("merged_from", text_array(p.merged_from, 2));
        top.raw("merged_provenance", array(p.merged_provenance_json, 2));
    }
    return top.str() + "\n";
}

void write_provenance_json(const std::filesystem::path& file, const Provenance& provenance) {
    write_file_atomically(file, provenance_json_text(provenance));
}

}  // namespace estbench
