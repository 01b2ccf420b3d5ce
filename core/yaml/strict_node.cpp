#include "yaml/strict_node.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

namespace estbench {

namespace {

int line_of(const YAML::Node& node, int fallback) {
    if (!node.IsDefined()) return fallback;
    const YAML::Mark mark = node.Mark();
    return mark.line < 0 ? fallback : mark.line + 1;
}

std::string join(std::initializer_list<const char*> words) {
    std::string text;
    for (const char* w : words) text += std::string(text.empty() ? "" : ", ") + w;
    return text;
}

std::string joined_key(const std::string& parent, const std::string& name) {
    return parent.empty() ? name : parent + "." + name;
}

[[noreturn]] void raise_yaml_error(const std::string& message) { throw YamlError(message); }

}  // namespace

std::string yaml_error_text(const std::filesystem::path& file, int line, const std::string& key,
                            const std::string& what) {
    std::string text = file.string();
    if (line > 0) text.append(":").append(std::to_string(line));
    text.append(": ").append(key.empty() ? std::string("(top level)") : key);
    return text + ": " + what;
}

YAML::Node load_yaml_text(const std::string& text, const std::filesystem::path& file, YamlRaise raise) {
    if (!raise) raise = raise_yaml_error;
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        raise(file.string() + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML: " + e.msg);
    }
    throw YamlError(file.string() + ": not valid YAML");  // not reached: raise throws
}

YAML::Node load_yaml_file(const std::filesystem::path& file, const std::string& kind, YamlRaise raise) {
    if (!raise) raise = raise_yaml_error;
    std::error_code error;
    // The resolved path: a relative path is read against the working folder, which a reader
    // of the message does not see.
    const std::filesystem::path resolved = std::filesystem::absolute(file, error).lexically_normal();
    if (!std::filesystem::is_regular_file(file, error)) {
        raise(file.string() + ": cannot read the " + kind + " file: no such file (resolved: " +
              resolved.string() + ")");
        throw YamlError("not reached: raise throws");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) raise(file.string() + ": cannot open the " + kind + " file (resolved: " + resolved.string() + ")");
    std::ostringstream bytes;
    bytes << in.rdbuf();
    return load_yaml_text(bytes.str(), file, raise);
}

StrictNode::StrictNode(std::filesystem::path file, YAML::Node node, std::string key, int line,
                       YamlRaise raise)
    : file_(std::move(file)), node_(std::move(node)), key_(std::move(key)), line_(line),
      raise_(raise ? raise : raise_yaml_error) {}

StrictNode StrictNode::root(std::filesystem::path file, YAML::Node node, YamlRaise raise) {
    const int line = line_of(node, 1);
    return StrictNode(std::move(file), std::move(node), "", line, raise);
}

std::string StrictNode::where() const {
    std::string text = file_.string();
    if (line_ > 0) text.append(":").append(std::to_string(line_));
    return text.append(": ").append(key_.empty() ? std::string("(top level)") : key_);
}

void StrictNode::fail(const std::string& what) const {
    raise_(yaml_error_text(file_, line_, key_, what));
    throw YamlError(where() + ": " + what);  // not reached: a raise function throws
}

std::string StrictNode::describe() const {
    if (!node_.IsDefined() || node_.IsNull()) return "nothing";
    if (node_.IsScalar()) return "'" + node_.Scalar() + "'";
    if (node_.IsSequence()) return "a list";
    return "a mapping";
}

StrictNode StrictNode::child(const std::string& name) const {
    const std::string key = joined_key(key_, name);
    if (!node_.IsMap()) return StrictNode(file_, YAML::Node(YAML::NodeType::Undefined), key, line_, raise_);
    const YAML::Node& self = node_;  // const: a lookup must not insert the key
    YAML::Node found = self[name];
    return StrictNode(file_, found, key, line_of(found, line_), raise_);
}

StrictNode StrictNode::required(const std::string& name) const {
    StrictNode found = child(name);
    if (!found.present()) found.fail("missing: this key is required");
    return found;
}

StrictNode StrictNode::element(std::size_t index) const {
    const YAML::Node& self = node_;
    YAML::Node found = self[index];
    return StrictNode(file_, found, key_ + "[" + std::to_string(index) + "]", line_of(found, line_), raise_);
}

std::vector<StrictNode::Entry> StrictNode::entries() const {
    if (!node_.IsMap()) fail("expected a mapping, got " + describe());
    std::vector<Entry> list;
    std::set<std::string> seen;
    for (const auto& entry : node_) {
        const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "?";
        const std::string key = joined_key(key_, name);
        StrictNode name_node(file_, entry.first, key, line_of(entry.first, line_), raise_);
        if (!seen.insert(name).second) name_node.fail("given twice");
        list.push_back({name_node, StrictNode(file_, entry.second, key, line_of(entry.second, line_), raise_)});
    }
    return list;
}

void StrictNode::require_mapping(std::initializer_list<const char*> allowed) const {
    if (!node_.IsMap()) fail("expected a mapping with keys " + join(allowed) + ", got " + describe());
    std::set<std::string> seen;
    for (const auto& entry : node_) {
        const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "?";
        const StrictNode key(file_, entry.first, joined_key(key_, name), line_of(entry.first, line_), raise_);
        const bool known = std::any_of(allowed.begin(), allowed.end(),
                                       [&](const char* a) { return name == a; });
        if (!known) key.fail("unknown key (expected one of: " + join(allowed) + ")");
        if (!seen.insert(name).second) key.fail("given twice");
    }
}

void StrictNode::require_list(std::size_t count) const {
    if (!node_.IsSequence()) fail("expected a list, got " + describe());
    if (count == 0 && node_.size() == 0) fail("expected a non-empty list");
    if (count != 0 && node_.size() != count)
        fail("expected a list of " + std::to_string(count) + " values, got " + std::to_string(node_.size()));
}

void StrictNode::require_sequence() const {
    if (!node_.IsSequence()) fail("expected a list, got " + describe());
}

int StrictNode::count_present(std::initializer_list<const char*> keys) const {
    int count = 0;
    for (const char* k : keys) count += child(k).present() ? 1 : 0;
    if (count > 1) fail("give only one of: " + join(keys));
    return count;
}

std::string StrictNode::as_text() const {
    if (!node_.IsScalar()) fail("expected a text, got " + describe());
    return node_.Scalar();
}

std::string StrictNode::as_identifier() const {
    const std::string text = as_text();
    const bool ok = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!ok) fail("expected a name of letters, digits, '_', '-' or '.', got '" + text + "'");
    return text;
}

bool StrictNode::as_bool() const {
    if (node_.IsScalar()) {
        const std::string& t = node_.Scalar();
        if (t == "true" || t == "yes" || t == "on") return true;
        if (t == "false" || t == "no" || t == "off") return false;
    }
    fail("expected true or false, got " + describe());
}

std::optional<double> StrictNode::number_if_any() const {
    if (!node_.IsScalar()) return std::nullopt;
    const std::string& text = node_.Scalar();
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') ++begin;
    double value = 0.0;
    const auto [ptr, error] = std::from_chars(begin, end, value);
    if (begin == end || error != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
    return value;
}

double StrictNode::as_number() const {
    if (!node_.IsScalar()) fail("expected a number, got " + describe());
    const std::optional<double> value = number_if_any();
    if (!value) fail("expected a finite number, got '" + node_.Scalar() + "'");
    return *value;
}

double StrictNode::as_positive_number() const {
    const double value = as_number();
    if (!(value > 0.0)) fail("expected a number > 0, got '" + node_.Scalar() + "'");
    return value;
}

double StrictNode::as_non_negative_number() const {
    const double value = as_number();
    if (value < 0.0) fail("expected a number >= 0, got '" + node_.Scalar() + "'");
    return value;
}

std::uint64_t StrictNode::as_unsigned() const {
    if (!node_.IsScalar()) fail("expected a whole number >= 0, got " + describe());
    const std::string& text = node_.Scalar();
    std::uint64_t value = 0;
    const auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc() || ptr != text.data() + text.size())
        fail("expected a whole number >= 0, got '" + text + "'");
    return value;
}

std::vector<double> StrictNode::as_numbers(std::size_t count) const {
    require_list(count);
    std::vector<double> values;
    for (std::size_t i = 0; i < node_.size(); ++i) values.push_back(element(i).as_number());
    return values;
}

std::vector<double> StrictNode::as_number_or_list() const {
    if (node_.IsSequence()) {
        if (node_.size() == 0) fail("expected a number or a non-empty list of numbers, got []");
        return as_numbers(0);
    }
    return {as_number()};
}

std::string StrictNode::as_choice(std::initializer_list<const char*> choices) const {
    const std::string text = as_text();
    for (const char* c : choices)
        if (text == c) return text;
    fail("expected one of " + join(choices) + ", got '" + text + "'");
}

}  // namespace estbench
