// The command line this process was started with, as one line (for provenance files).
#pragma once

#include <fstream>
#include <iterator>
#include <string>

namespace estbench::cli {

// Arguments from /proc/self/cmdline, single-quoted where they hold blanks or quotes.
inline std::string command_line_text() {
    std::ifstream in("/proc/self/cmdline", std::ios::binary);
    const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string text, argument;
    auto flush = [&] {
        if (argument.find_first_of(" \t'\"") != std::string::npos) {
            std::string quoted = "'";
            for (char c : argument) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
            argument = quoted + "'";
        }
        text += (text.empty() ? "" : " ") + argument;
        argument.clear();
    };
    for (char c : raw) {
        if (c == '\0') flush();
        else argument += c;
    }
    if (!argument.empty()) flush();
    return text;
}

}  // namespace estbench::cli
