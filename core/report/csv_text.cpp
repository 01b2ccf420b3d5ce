#include "report/csv_text.hpp"

#include "report/number_text.hpp"

#include <cmath>

namespace estbench {

void append_csv_text(std::string& out, std::string_view text) {
    std::string cell(text);
    for (char& c : cell)
        if (c == '\n' || c == '\r') c = ' ';
    const bool blank_edge = !cell.empty() && (cell.front() == ' ' || cell.front() == '\t' ||
                                              cell.back() == ' ' || cell.back() == '\t');
    if (cell.find_first_of(",\"") == std::string::npos && !blank_edge) {
        out += cell;
        return;
    }
    out += '"';
    for (char c : cell) {
        if (c == '"') out += '"';
        out += c;
    }
    out += '"';
}

void append_csv_number(std::string& out, double value) {
    if (std::isnan(value)) return;
    append_number(out, value);
}

}  // namespace estbench
