// Text cells for the CSV files estbench writes: RFC 4180 quoting where needed, numbers in
// their exact shortest form, and an empty cell for a metric that does not apply (NaN).
#pragma once

#include <string>
#include <string_view>

namespace estbench {

// Appends `text` as one CSV cell: quoted (with "" for ") when it holds a comma, a quote or
// leading or trailing blanks; line breaks become spaces (one row stays one line).
void append_csv_text(std::string& out, std::string_view text);

// Appends a number (number_text), or nothing for NaN.
void append_csv_number(std::string& out, double value);

}  // namespace estbench
