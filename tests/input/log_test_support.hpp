// Shared by the reader tests: read a CSV text through the real reader, and expect a
// LogReadError at a given line and column.
#pragma once

#include "input/read_position_log.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <string>

namespace estbench::testing {

struct MalformedCase {
    const char* name;      // what is wrong
    const char* content;   // the whole file
    std::size_t line;      // expected 1-based line (0: none)
    std::size_t column;    // expected 1-based column (0: none)
    const char* column_name;
    const char* words;     // expected in the message
};

inline void expect_read_error(const MalformedCase& c, LogFormat format) {
    ScratchDir dir;
    const auto file = dir.write("log.csv", c.content);
    try {
        read_position_log(file, format);
        ADD_FAILURE() << c.name << ": no LogReadError";
    } catch (const LogReadError& e) {
        const std::string message = e.what();
        EXPECT_EQ(e.file(), file) << c.name;
        EXPECT_EQ(e.line(), c.line) << c.name << ": " << message;
        EXPECT_EQ(e.column(), c.column) << c.name << ": " << message;
        EXPECT_EQ(e.column_name(), c.column_name) << c.name << ": " << message;
        EXPECT_NE(message.find(c.words), std::string::npos) << c.name << ": " << message;
        // The message itself carries the file and, when known, the line and column.
        EXPECT_EQ(message.rfind(file.string(), 0), 0u) << message;
        if (c.line > 0) {
            EXPECT_NE(message.find("line " + std::to_string(c.line)), std::string::npos) << message;
        }
        if (c.column > 0) {
            EXPECT_NE(message.find("column " + std::to_string(c.column)), std::string::npos)
                << message;
        }
    }
}

}  // namespace estbench::testing
