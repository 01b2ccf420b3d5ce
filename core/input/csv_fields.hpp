// Numbers in CSV fields, parsed with std::from_chars: exact (correctly rounded), locale-free,
// and strict: the whole field must be the number. Each function returns a problem description
// ("expected ..., got '...'") instead of a value when the text is not what was expected.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

namespace estbench {

// A value, or the sentence saying why the field is not one.
template <class T>
using FieldValue = std::variant<T, std::string>;

// A finite decimal number, e.g. "0.25", "-1e-3", "+2". Rejects nan, inf, text and empty fields.
FieldValue<double> parse_finite_double(std::string_view field, std::string_view unit);

// A base-10 integer, e.g. "1700000000123456789" (ns). Rejects fractions, exponents and overflow.
FieldValue<std::int64_t> parse_int64(std::string_view field, std::string_view unit);
FieldValue<std::uint64_t> parse_uint64(std::string_view field, std::string_view unit);

// The field as it should appear in a message: quoted, shortened if long.
std::string quote_field(std::string_view field);

}  // namespace estbench
