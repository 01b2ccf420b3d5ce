#include "input/csv_fields.hpp"

#include <charconv>
#include <cmath>
#include <system_error>
#include <type_traits>

namespace estbench {

namespace {

std::string_view without_plus(std::string_view field) {
    // from_chars takes no leading '+', but spreadsheets write one.
    if (field.size() > 1 && field.front() == '+' && field[1] != '-') field.remove_prefix(1);
    return field;
}

std::string in_unit(std::string_view unit) {
    return unit.empty() ? std::string() : " (" + std::string(unit) + ")";
}

template <class Integer>
FieldValue<Integer> parse_integer(std::string_view field, std::string_view unit) {
    const char* kind = std::is_signed_v<Integer> ? "an integer" : "a non-negative integer";
    if (field.empty()) return std::string("expected ") + kind + in_unit(unit) + ", the field is empty";
    const std::string_view digits = without_plus(field);
    Integer value{};
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc::result_out_of_range)
        return std::string("expected ") + kind + in_unit(unit) + ", got " + quote_field(field) +
               ", which is out of range";
    if (error != std::errc() || end != digits.data() + digits.size())
        return std::string("expected ") + kind + in_unit(unit) + ", got " + quote_field(field);
    return value;
}

}  // namespace

std::string quote_field(std::string_view field) {
    constexpr std::size_t kShown = 40;
    if (field.size() <= kShown) return "'" + std::string(field) + "'";
    return "'" + std::string(field.substr(0, kShown)) + "...'";
}

FieldValue<double> parse_finite_double(std::string_view field, std::string_view unit) {
    if (field.empty()) return "expected a number" + in_unit(unit) + ", the field is empty";
    const std::string_view number = without_plus(field);
    double value = 0.0;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value,
                                              std::chars_format::general);
    if (error == std::errc::result_out_of_range)
        return "expected a finite number" + in_unit(unit) + ", got " + quote_field(field) +
               ", which is out of the range of a double";
    if (error != std::errc() || end != number.data() + number.size())
        return "expected a number" + in_unit(unit) + ", got " + quote_field(field);
    if (!std::isfinite(value))
        return "expected a finite number" + in_unit(unit) + ", got " + quote_field(field);
    return value;
}

FieldValue<std::int64_t> parse_int64(std::string_view field, std::string_view unit) {
    return parse_integer<std::int64_t>(field, unit);
}

FieldValue<std::uint64_t> parse_uint64(std::string_view field, std::string_view unit) {
    return parse_integer<std::uint64_t>(field, unit);
}

}  // namespace estbench
