// The plain CSV reader (t,q1,...,qN): exact values from a fixture and from edge-case texts,
// and one malformed file per error, each located at its line and column.
#include "input/log_test_support.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

using testing::MalformedCase;
using testing::ScratchDir;

LoadedLog read_text(const std::string& content) {
    ScratchDir dir;
    return read_position_log(dir.write("log.csv", content), LogFormat::plain);
}

TEST(PlainLogReader, ReadsTheFixtureExactly) {
    const LoadedLog loaded =
        read_position_log(ESTBENCH_SOURCE_DIR "/tests/fixtures/input/plain_ramp.csv");
    EXPECT_EQ(loaded.format, LogFormat::plain);
    EXPECT_EQ(loaded.time_origin_ns, 0);
    const PositionLog& log = loaded.log;
    ASSERT_EQ(log.joint_count(), 3u);
    ASSERT_EQ(log.sample_count(), 5u);
    EXPECT_EQ(log.joint_names, (std::vector<std::string>{"q1", "q2", "q3"}));
    EXPECT_EQ(log.time_s, (std::vector<double>{0, 0.125, 0.25, 0.375, 0.5}));
    for (std::size_t k = 0; k < 5; ++k) {
        const double t = log.time_s[k];
        EXPECT_EQ(log.position_rad.at(k, 0), 0.5 + t);
        EXPECT_EQ(log.position_rad.at(k, 1), -1 - 2 * t);
        EXPECT_EQ(log.position_rad.at(k, 2), t * t);
    }
    EXPECT_EQ(log.missed_samples, (std::vector<std::uint32_t>(5, 0)));
}

TEST(PlainLogReader, ParsesDecimalsCorrectlyRounded) {
    // fccp's own float parser accumulates digit by digit; from_chars gives the nearest double.
    const PositionLog log = read_text("t,q1\n0.1,0.3\n0.7,2.2250738585072014e-308\n").log;
    EXPECT_EQ(log.time_s[0], 0.1);
    EXPECT_EQ(log.time_s[1], 0.7);
    EXPECT_EQ(log.position_rad.at(0, 0), 0.3);
    EXPECT_EQ(log.position_rad.at(1, 0), 2.2250738585072014e-308);
}

TEST(PlainLogReader, AcceptsSpacesSignsExponentsQuotesCrlfBomAndBlankLines) {
    const PositionLog log =
        read_text("\xEF\xBB\xBF\"t\", q1 ,q2\r\n"
                  "\r\n"
                  " 0 , +1.5 ,-0\r\n"
                  "\t1e-3,\"-2\",3E2\r\n"
                  "\n")
            .log;
    ASSERT_EQ(log.sample_count(), 2u);
    EXPECT_EQ(log.time_s, (std::vector<double>{0.0, 0.001}));
    EXPECT_EQ(log.position_rad.data, (std::vector<double>{1.5, -0.0, -2.0, 300.0}));
}

TEST(PlainLogReader, ReadsAFileWithoutAFinalNewline) {
    const PositionLog log = read_text("t,q1\n0,1\n1,2").log;
    EXPECT_EQ(log.sample_count(), 2u);
    EXPECT_EQ(log.position_rad.at(1, 0), 2.0);
}

TEST(PlainLogReader, ReportsEachMalformedFileAtItsLineAndColumn) {
    const MalformedCase cases[] = {
        {"first column not t", "time,q1\n0,1\n", 1, 1, "time", "expected the column 't'"},
        {"no joint column", "t\n0\n", 1, 2, "", "missing column 'q1'"},
        {"joint columns out of order", "t,q1,q3\n0,1,2\n", 1, 3, "q3", "expected the column 'q2'"},
        {"estimates file as input", "t,q1,qd1,qdd1\n0,1,0,0\n", 1, 3, "qd1",
         "expected the column 'q2'"},
        {"trailing comma in header", "t,q1,\n0,1,\n", 1, 3, "", "expected the column 'q2'"},
        {"text in a position", "t,q1,q2\n0,1,2\n1,abc,2\n", 3, 2, "q1",
         "expected a number (rad), got 'abc'"},
        {"NaN position", "t,q1,q2\n0,1,nan\n", 2, 3, "q2", "expected a finite number (rad), got 'nan'"},
        {"infinite time", "t,q1\n0,1\ninf,1\n", 3, 1, "t", "expected a finite number (s), got 'inf'"},
        {"text in time", "t,q1\n0s,1\n", 2, 1, "t", "expected a number (s), got '0s'"},
        {"number with trailing text", "t,q1\n0,1.5rad\n", 2, 2, "q1", "got '1.5rad'"},
        {"overflowing number", "t,q1\n0,1e999\n", 2, 2, "q1", "out of the range of a double"},
        {"empty field", "t,q1,q2\n0,,1\n", 2, 2, "q1", "the field is empty"},
        {"short row", "t,q1,q2\n0,1,2\n1,2\n", 3, 3, "", "expected 3 fields as in the header, got 2"},
        {"long row", "t,q1\n0,1\n1,2,3\n", 3, 3, "", "expected 2 fields as in the header, got 3"},
        {"repeated time", "t,q1\n0,1\n0.1,1\n0.1,2\n", 4, 1, "t",
         "time 0.1 s is not after 0.1 s on line 3; times must strictly increase"},
        {"time going back", "t,q1\n0,1\n\n2,1\n1,2\n", 5, 1, "t", "time 1 s is not after 2 s on line 4"},
        {"unclosed quote", "t,q1\n0,\"1\n", 2, 0, "", "never closed"},
        {"header only", "t,q1,q2\n", 0, 0, "", "no samples"},
        {"header and blank lines only", "t,q1\n\n\n", 0, 0, "", "no samples"},
        {"empty file", "", 0, 0, "", "the file is empty"},
        {"blank file", "\n \n\t\n", 0, 0, "", "the file is empty"},
    };
    for (const MalformedCase& c : cases) testing::expect_read_error(c, LogFormat::plain);
}

}  // namespace
}  // namespace estbench
