// Numbers in the scenario reader's messages: `precision` significant digits, no trailing zeros
// ("1200", "0.35"). The reader does not link the reporting layer, which has its own.
#pragma once

#include <string>

namespace estbench {

std::string format_number(double value, int precision = 4);

}  // namespace estbench
