#include "tuning/tuning_records.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace estbench {

namespace {

// %.17g round-trips every double, so a replayed value is the value measured.
std::string exact(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.17g", v);
    return text;
}

std::vector<std::string> split_tabs(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const auto tab = line.find('\t', start);
        fields.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
        if (tab == std::string::npos) return fields;
        start = tab + 1;
    }
}

bool to_size(const std::string& text, std::size_t& out) {
    auto [p, e] = std::from_chars(text.data(), text.data() + text.size(), out);
    return e == std::errc() && p == text.data() + text.size() && !text.empty();
}

bool to_double(const std::string& text, double& out) {
    if (text == "nan") { out = std::nan(""); return true; }
    if (text == "inf") { out = HUGE_VAL; return true; }
    char* end = nullptr;
    out = std::strtod(text.c_str(), &end);
    return !text.empty() && end == text.c_str() + text.size();
}

std::string join_values(const std::vector<double>& values) {
    std::string text;
    for (double v : values) text += (text.empty() ? "" : " ") + exact(v);
    return text;
}

bool parse_values(const std::string& text, std::vector<double>& values) {
    std::istringstream in(text);
    std::string word;
    while (in >> word) {
        double v = 0.0;
        if (!to_double(word, v)) return false;
        values.push_back(v);
    }
    return true;
}

}  // namespace

std::string one_line(std::string text) {
    for (char& c : text)
        if (c == '\t' || c == '\n' || c == '\r') c = ' ';
    return text;
}

std::string measurement_line(const Measurement& m) {
    return "M\t" + std::to_string(m.index) + "\t" + std::to_string(m.scenario) + "\t" +
           (m.value.ok ? "ok" : "failed") + "\t" + exact(m.value.value) + "\t" + one_line(m.value.note) + "\n";
}

std::string begin_measurement_line(std::size_t index, std::size_t scenario) {
    return "B\t" + std::to_string(index) + "\t" + std::to_string(scenario) + "\n";
}

std::string history_line(const HistoryRecord& r) {
    return "R\t" + r.objective + "\t" + r.phase + "\t" + std::to_string(r.evaluation) + "\t" + r.params +
           "\t" + exact(r.value) + "\t" + r.per_scenario + "\t" + one_line(r.note) + "\n";
}

std::string chosen_line(const ChosenConfiguration& c) {
    return "C\t" + c.objective + "\t" + join_values(c.parameter_values) + "\t" + c.params + "\t" +
           exact(c.training_value) + "\t" + std::to_string(c.evaluations) + "\t" + one_line(c.search_space) +
           "\t" + one_line(c.at_bound) + "\n";
}

std::string begin_held_out_line(const std::string& run_id) { return "H\t" + run_id + "\n"; }
std::string end_held_out_line(const std::string& run_id) { return "h\t" + run_id + "\n"; }

std::optional<ReportLine> parse_report_line(const std::string& line) {
    const std::vector<std::string> f = split_tabs(line);
    ReportLine out;
    out.kind = f[0];
    if (out.kind == kJobDoneLine && f.size() == 1) return out;
    if (out.kind == "M" && f.size() == 6) {
        Measurement& m = out.measurement;
        if (!to_size(f[1], m.index) || !to_size(f[2], m.scenario) || !to_double(f[4], m.value.value))
            return std::nullopt;
        if (f[3] != "ok" && f[3] != "failed") return std::nullopt;
        m.value.ok = f[3] == "ok";
        m.value.note = f[5];
        return out;
    }
    if (out.kind == "B" && f.size() == 3) {
        if (!to_size(f[1], out.measurement.index) || !to_size(f[2], out.measurement.scenario))
            return std::nullopt;
        return out;
    }
    if (out.kind == "R" && f.size() == 8) {
        HistoryRecord& r = out.history;
        r.objective = f[1];
        r.phase = f[2];
        r.params = f[4];
        r.per_scenario = f[6];
        r.note = f[7];
        if (!to_size(f[3], r.evaluation) || !to_double(f[5], r.value)) return std::nullopt;
        return out;
    }
    if (out.kind == "C" && f.size() == 8) {
        ChosenConfiguration& c = out.chosen;
        c.objective = f[1];
        c.params = f[3];
        c.search_space = f[6];
        c.at_bound = f[7];
        if (!parse_values(f[2], c.parameter_values) || !to_double(f[4], c.training_value) ||
            !to_size(f[5], c.evaluations))
            return std::nullopt;
        return out;
    }
    if ((out.kind == "H" || out.kind == "h") && f.size() == 2) {
        out.run_id = f[1];
        return out;
    }
    return std::nullopt;
}

}  // namespace estbench
