#include "matrix/yaml_fields.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

namespace estbench {

namespace {

std::string scalar_text(const YAML::Node& node) {
    if (node.IsScalar()) return node.Scalar();
    if (node.IsSequence()) return "a list";
    if (node.IsMap()) return "a mapping";
    return "nothing";
}

}  // namespace

int YamlPlace::line() const {
    if (!node_.IsDefined()) return 0;
    const YAML::Mark mark = node_.Mark();
    return mark.line < 0 ? 0 : mark.line + 1;
}

std::string YamlPlace::where() const {
    std::string text = file_.string();
    if (const int l = line(); l > 0) text += ":" + std::to_string(l);
    text += ": ";
    text += key_.empty() ? "(top level)" : key_;
    return text;
}

void YamlPlace::fail(const std::string& expected) const {
    throw MatrixError(where() + ": " + expected);
}

YamlPlace YamlPlace::child(const std::string& name) const {
    const std::string key = key_.empty() ? name : key_ + "." + name;
    // A missing child keeps the parent's node for its line number, but reads as absent.
    if (!node_.IsMap()) return YamlPlace(file_, YAML::Node(YAML::NodeType::Undefined), key);
    YAML::Node found = node_[name];
    if (!found.IsDefined()) return YamlPlace(file_, YAML::Node(YAML::NodeType::Undefined), key);
    return YamlPlace(file_, found, key);
}

YamlPlace YamlPlace::element(std::size_t index) const {
    return YamlPlace(file_, node_[index], key_ + "[" + std::to_string(index) + "]");
}

void YamlPlace::require_mapping(std::initializer_list<const char*> allowed) const {
    if (!node_.IsMap()) fail("expected a mapping, got " + scalar_text(node_));
    for (const auto& entry : node_) {
        const std::string name = entry.first.as<std::string>();
        const bool known = std::any_of(allowed.begin(), allowed.end(),
                                       [&](const char* a) { return name == a; });
        if (!known) {
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            const std::string key = key_.empty() ? name : key_ + "." + name;
            YamlPlace(file_, entry.first, key).fail("unknown key (expected one of: " + list + ")");
        }
    }
}

void YamlPlace::require_sequence() const {
    if (!node_.IsSequence()) fail("expected a list, got " + scalar_text(node_));
}

YamlPlace YamlPlace::required(const std::string& name) const {
    YamlPlace found = child(name);
    if (!found.present())
        YamlPlace(file_, node_, found.key()).fail("missing (this key is required)");
    return found;
}

std::string YamlPlace::as_string() const {
    if (!node_.IsScalar()) fail("expected a text, got " + scalar_text(node_));
    return node_.Scalar();
}

std::string YamlPlace::as_identifier() const {
    const std::string text = as_string();
    const bool ok = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.';
    });
    if (!ok) fail("expected a name of letters, digits, '_', '-' or '.', got '" + text + "'");
    return text;
}

double YamlPlace::as_finite_number() const {
    if (!node_.IsScalar()) fail("expected a number, got " + scalar_text(node_));
    const std::string& text = node_.Scalar();
    double value = 0.0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') ++begin;
    auto [ptr, error] = std::from_chars(begin, end, value);
    if (error != std::errc() || ptr != end || !std::isfinite(value))
        fail("expected a finite number, got '" + text + "'");
    return value;
}

double YamlPlace::as_positive_number() const {
    const double value = as_finite_number();
    if (!(value > 0.0)) fail("expected a positive number, got '" + node_.Scalar() + "'");
    return value;
}

std::uint64_t YamlPlace::as_unsigned() const {
    if (!node_.IsScalar()) fail("expected a whole number >= 0, got " + scalar_text(node_));
    const std::string& text = node_.Scalar();
    std::uint64_t value = 0;
    auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || ptr != text.data() + text.size() || text.empty())
        fail("expected a whole number >= 0, got '" + text + "'");
    return value;
}

std::vector<double> YamlPlace::as_number_or_list() const {
    if (node_.IsSequence()) {
        if (node_.size() == 0) fail("expected a number or a non-empty list of numbers");
        std::vector<double> values;
        for (std::size_t i = 0; i < node_.size(); ++i)
            values.push_back(element(i).as_finite_number());
        return values;
    }
    return {as_finite_number()};
}

}  // namespace estbench
