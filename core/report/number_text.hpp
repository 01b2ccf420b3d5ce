// Numbers as text for output files: the shortest decimal that reads back as the same double
// (std::to_chars), so files round-trip exactly and the same value always gives the same bytes.
#pragma once

#include <string>

namespace estbench {

// Appends e.g. "0.1", "-2.5e-07", "3" to `out`. NaN and infinities appear as "nan", "inf", "-inf".
void append_number(std::string& out, double value);
std::string number_text(double value);

// A number for people (tables, plans): `pattern` is one printf conversion of a double, e.g.
// "%.1f"; not for files that must read back exactly.
std::string printf_text(const char* pattern, double value);

inline constexpr double kDegreesPerRadian = 57.29577951308232;

}  // namespace estbench
