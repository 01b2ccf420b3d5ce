#include "scenario/number_text.hpp"

#include <sstream>

namespace estbench {

std::string format_number(double value, int precision) {
    std::ostringstream text;
    text.precision(precision);
    text << value;
    return text.str();
}

}  // namespace estbench
