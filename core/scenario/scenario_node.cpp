#include "scenario/scenario_node.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

namespace estbench {

namespace {

int line_of(const YAML::Node& node, int fallback) {
    if (!node.IsDefined()) return fallback;
    const YAML::Mark mark = node.Mark();
    return mark.line < 0 ? fallback : mark.line + 1;
}

std::string describe(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return "nothing";
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list";
    return "a mapping";
}

std::string join(std::initializer_list<const char*> words) {
    std::string text;
    for (const char* w : words) text += std::string(text.empty() ? "" : ", ") + w;
    return text;
}

}  // namespace

ScenarioNode ScenarioNode::root(std::filesystem::path file, YAML::Node node) {
    const int line = line_of(node, 1);
    return ScenarioNode(std::move(file), std::move(node), "", line);
}

std::string ScenarioNode::where() const {
    std::string text = file_.string();
    if (line_ > 0) text.append(":").append(std::to_string(line_));
    text.append(": ").append(key_.empty() ? std::string("(top level)") : key_);
    return text;
}

void ScenarioNode::fail(const std::string& what) const { throw ScenarioError(where() + ": " + what); }

ScenarioNode ScenarioNode::child(const std::string& name) const {
    const std::string key = key_.empty() ? name : key_ + "." + name;
    if (!node_.IsMap()) return ScenarioNode(file_, YAML::Node(YAML::NodeType::Undefined), key, line_);
    const YAML::Node& self = node_;
    YAML::Node found = self[name];
    return ScenarioNode(file_, found, key, line_of(found, line_));
}

ScenarioNode ScenarioNode::required(const std::string& name) const {
    ScenarioNode found = child(name);
    if (!found.present()) found.fail("missing: this key is required");
    return found;
}

ScenarioNode ScenarioNode::element(std::size_t index) const {
    const YAML::Node& self = node_;
    YAML::Node found = self[index];
    return ScenarioNode(file_, found, key_ + "[" + std::to_string(index) + "]", line_of(found, line_));
}

void ScenarioNode::require_mapping(std::initializer_list<const char*> allowed) const {
    if (!node_.IsMap()) fail("expected a mapping of keys, got " + describe(node_));
    std::set<std::string> seen;
    for (const auto& entry : node_) {
        const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "?";
        const bool known = std::any_of(allowed.begin(), allowed.end(),
                                       [&](const char* a) { return name == a; });
        if (!known) {
            const std::string key = key_.empty() ? name : key_ + "." + name;
            ScenarioNode(file_, entry.first, key, line_of(entry.first, line_))
                .fail("unknown key (expected one of: " + join(allowed) + ")");
        }
        if (!seen.insert(name).second) {
            const std::string key = key_.empty() ? name : key_ + "." + name;
            ScenarioNode(file_, entry.first, key, line_of(entry.first, line_)).fail("given twice");
        }
    }
}

void ScenarioNode::require_list(std::size_t count) const {
    if (!node_.IsSequence()) fail("expected a list, got " + describe(node_));
    if (count == 0 && node_.size() == 0) fail("expected a non-empty list");
    if (count != 0 && node_.size() != count)
        fail("expected a list of " + std::to_string(count) + " values, got " +
             std::to_string(node_.size()));
}

int ScenarioNode::count_present(std::initializer_list<const char*> keys) const {
    int count = 0;
    for (const char* k : keys) count += child(k).present() ? 1 : 0;
    if (count > 1) fail("give only one of: " + join(keys));
    return count;
}

std::string ScenarioNode::as_text() const {
    if (!node_.IsScalar()) fail("expected a text, got " + describe(node_));
    return node_.Scalar();
}

std::string ScenarioNode::as_identifier() const {
    const std::string text = as_text();
    const bool ok = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!ok) fail("expected a name of letters, digits, '_', '-' or '.', got '" + text + "'");
    return text;
}

bool ScenarioNode::as_bool() const {
    if (node_.IsScalar()) {
        const std::string& t = node_.Scalar();
        if (t == "true" || t == "yes" || t == "on") return true;
        if (t == "false" || t == "no" || t == "off") return false;
    }
    fail("expected true or false, got " + describe(node_));
}

double ScenarioNode::as_number() const {
    if (!node_.IsScalar()) fail("expected a number, got " + describe(node_));
    const std::string& text = node_.Scalar();
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') ++begin;
    double value = 0.0;
    const auto [ptr, error] = std::from_chars(begin, end, value);
    if (begin == end || error != std::errc() || ptr != end || !std::isfinite(value))
        fail("expected a finite number, got '" + text + "'");
    return value;
}

double ScenarioNode::as_positive_number() const {
    const double value = as_number();
    if (!(value > 0.0)) fail("expected a number > 0, got '" + node_.Scalar() + "'");
    return value;
}

double ScenarioNode::as_non_negative_number() const {
    const double value = as_number();
    if (value < 0.0) fail("expected a number >= 0, got '" + node_.Scalar() + "'");
    return value;
}

std::vector<double> ScenarioNode::as_numbers(std::size_t count) const {
    require_list(count);
    std::vector<double> values;
    for (std::size_t i = 0; i < node_.size(); ++i) values.push_back(element(i).as_number());
    return values;
}

std::string ScenarioNode::as_choice(std::initializer_list<const char*> choices) const {
    const std::string text = as_text();
    for (const char* c : choices)
        if (text == c) return text;
    fail("expected one of " + join(choices) + ", got '" + text + "'");
}

}  // namespace estbench
