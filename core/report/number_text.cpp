#include "report/number_text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace estbench {

void append_number(std::string& out, double value) {
    if (std::isnan(value)) {
        out += "nan";  // one spelling, whatever the NaN's sign or payload
        return;
    }
    char text[32];
    const auto result = std::to_chars(text, text + sizeof text, value);
    out.append(text, result.ptr);
}

std::string number_text(double value) {
    std::string text;
    append_number(text, value);
    return text;
}

std::string printf_text(const char* pattern, double value) {
    char text[64];
    std::snprintf(text, sizeof text, pattern, value);
    return text;
}

}  // namespace estbench
