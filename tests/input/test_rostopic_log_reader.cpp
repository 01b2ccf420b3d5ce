// The `rostopic echo -p /joint_states` reader: header stamps (ns) become seconds since the
// first stamp, exactly; seq jumps become gaps; joint names come from field.nameK; and every
// malformed file is reported at its line and column.
#include "input/log_test_support.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

using testing::MalformedCase;
using testing::ScratchDir;

constexpr const char* kHeader =
    "%time,field.header.seq,field.header.stamp,field.header.frame_id,field.name0,field.name1,"
    "field.position0,field.position1\n";

LoadedLog read_text(const std::string& content) {
    ScratchDir dir;
    return read_position_log(dir.write("joint_states.csv", content), LogFormat::rostopic);
}

TEST(RostopicLogReader, ReadsTheFixtureWithItsGapExactly) {
    const LoadedLog loaded =
        read_position_log(ESTBENCH_SOURCE_DIR "/tests/fixtures/input/rostopic_gap.csv");
    EXPECT_EQ(loaded.format, LogFormat::rostopic);
    EXPECT_EQ(loaded.time_origin_ns, 1700000000100000000);
    const PositionLog& log = loaded.log;
    ASSERT_EQ(log.joint_count(), 2u);
    ASSERT_EQ(log.sample_count(), 4u);
    EXPECT_EQ(log.joint_names, (std::vector<std::string>{"shoulder", "elbow"}));
    // Stamps are the first stamp + 0, 1, 4, 5 steps of 1953125 ns = 1/512 s: exact doubles.
    EXPECT_EQ(log.time_s, (std::vector<double>{0.0, 1.0 / 512, 4.0 / 512, 5.0 / 512}));
    // seq 41, 42, 45, 46: messages 43 and 44 were dropped before the third sample.
    EXPECT_EQ(log.missed_samples, (std::vector<std::uint32_t>{0, 0, 2, 0}));
    for (std::size_t k = 0; k < 4; ++k) {
        EXPECT_EQ(log.position_rad.at(k, 0), 0.5 + log.time_s[k]) << k;
        EXPECT_EQ(log.position_rad.at(k, 1), -1.0 - 2.0 * log.time_s[k]) << k;
    }
}

TEST(RostopicLogReader, ConvertsNanosecondsToSecondsSinceTheFirstStampCorrectlyRounded) {
    const LoadedLog loaded = read_text(std::string(kHeader) +
                                       "5,1,1000000000000000000,,a,b,0,0\n"
                                       "6,2,1000000000001000000,,a,b,0,0\n"
                                       "7,3,1000000003000000001,,a,b,0,0\n");
    EXPECT_EQ(loaded.time_origin_ns, 1000000000000000000);
    EXPECT_EQ(loaded.log.time_s, (std::vector<double>{0.0, 1000000 / 1e9, 3000000001 / 1e9}));
    EXPECT_EQ(loaded.log.time_s[1], 0.001);
}

TEST(RostopicLogReader, ReadsMessagesWithoutNamesVelocitiesOrEfforts) {
    const PositionLog log = read_text("%time,field.header.seq,field.header.stamp,field.header.frame_id,"
                                      "field.position0,field.position1,field.position2\n"
                                      "1,7,10,base,1,2,3\n"
                                      "2,8,20,base,4,5,6\n")
                                .log;
    EXPECT_EQ(log.joint_names, (std::vector<std::string>{"q1", "q2", "q3"}));
    EXPECT_EQ(log.time_s, (std::vector<double>{0.0, 1e-8}));
    EXPECT_EQ(log.position_rad.data, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

TEST(RostopicLogReader, IgnoresEmptyAndTextVelocityAndEffortFields) {
    const PositionLog log = read_text(
        "%time,field.header.seq,field.header.stamp,field.header.frame_id,field.name0,"
        "field.position0,field.velocity0,field.effort0\n"
        "1,1,100,,j,0.25,,\n"
        "2,2,200,,j,0.5,n/a,\n")
                                .log;
    EXPECT_EQ(log.position_rad.data, (std::vector<double>{0.25, 0.5}));
}

TEST(RostopicLogReader, RepeatedOrResetSeqIsNoGap) {
    const PositionLog log = read_text(std::string(kHeader) +
                                      "1,5,100,,a,b,0,0\n"
                                      "2,5,200,,a,b,0,0\n"    // repeated: unknown, not a gap
                                      "3,0,300,,a,b,0,0\n"    // publisher restarted
                                      "4,1,400,,a,b,0,0\n"
                                      "5,11,500,,a,b,0,0\n")  // 9 lost
                                .log;
    EXPECT_EQ(log.missed_samples, (std::vector<std::uint32_t>{0, 0, 0, 0, 9}));
}

TEST(RostopicLogReader, UsesTheNamesOfTheFirstMessageAndKeepsDefaultsForEmptyOnes) {
    const PositionLog log = read_text(std::string(kHeader) + "1,1,100,,,elbow,0,0\n").log;
    EXPECT_EQ(log.joint_names, (std::vector<std::string>{"q1", "elbow"}));
}

// The header and first row most malformed cases share, as literals so cases can be spliced.
#define HEADER                                                                                 \
    "%time,field.header.seq,field.header.stamp,field.header.frame_id,field.name0,field.name1," \
    "field.position0,field.position1\n"
#define ROW "1,1,100,,a,b,0,0\n"

TEST(RostopicLogReader, ReportsEachMalformedFileAtItsLineAndColumn) {
    const MalformedCase cases[] = {
        {"no header stamp",
         "%time,field.header.seq,field.header.frame_id,field.position0\n1,1,,0\n", 1, 0, "",
         "missing column 'field.header.stamp'"},
        {"no positions",
         "%time,field.header.seq,field.header.stamp,field.header.frame_id,field.name0\n1,1,1,,a\n",
         1, 0, "", "missing column 'field.position0'"},
        {"a position column missing",
         "%time,field.header.seq,field.header.stamp,field.position0,field.position2\n1,1,1,0,0\n",
         1, 0, "", "missing column 'field.position1'"},
        {"names and positions differ in count",
         "%time,field.header.seq,field.header.stamp,field.name0,field.position0,field.position1\n"
         "1,1,1,a,0,0\n",
         1, 0, "", "joint count mismatch: 1 field.nameK columns but 2 field.positionK columns"},
        {"velocities and positions differ in count",
         "%time,field.header.seq,field.header.stamp,field.position0,field.velocity0,"
         "field.velocity1\n1,1,1,0,0,0\n",
         1, 0, "", "joint count mismatch: 2 field.velocityK columns but 1 field.positionK columns"},
        {"duplicated column",
         "%time,field.header.seq,field.header.stamp,field.position0,field.position0\n1,1,1,0,0\n",
         1, 5, "field.position0", "appears twice"},
        {"%time not first", "field.header.seq,%time,field.header.stamp,field.position0\n1,1,1,0\n",
         1, 1, "field.header.seq", "expected the column '%time' first"},
        {"text stamp", HEADER ROW "2,2,abc,,a,b,0,0\n", 3, 3, "field.header.stamp",
         "expected an integer (ns), got 'abc'"},
        {"fractional stamp", HEADER ROW "2,2,1.5e9,,a,b,0,0\n", 3, 3, "field.header.stamp",
         "got '1.5e9'"},
        {"repeated stamp", HEADER ROW "2,2,100,,a,b,0,0\n", 3, 3, "field.header.stamp",
         "header stamp 100 ns is not after 100 ns on line 2"},
        {"stamp going back", HEADER ROW "2,2,99,,a,b,0,0\n", 3, 3, "field.header.stamp",
         "99 ns is not after 100 ns"},
        {"NaN position", HEADER ROW "2,2,200,,a,b,0,nan\n", 3, 8, "field.position1",
         "expected a finite number (rad), got 'nan'"},
        {"text position", HEADER ROW "2,2,200,,a,b,zero,0\n", 3, 7, "field.position0",
         "expected a number (rad), got 'zero'"},
        {"negative seq", HEADER ROW "2,-1,200,,a,b,0,0\n", 3, 2, "field.header.seq",
         "expected a non-negative integer"},
        {"joint set changes", HEADER ROW "2,2,200,,a,wrist,0,0\n", 3, 6, "field.name1",
         "joint name 'wrist' differs from 'b' in the first message"},
        {"short row", HEADER ROW "2,2,200,,a,b,0\n", 3, 8, "",
         "expected 8 fields as in the header, got 7"},
        {"text receipt time", HEADER "x,1,100,,a,b,0,0\n", 2, 1, "%time",
         "expected an integer (ns), got 'x'"},
        {"stamp overflowing 64 bits", HEADER "1,1,99999999999999999999,,a,b,0,0\n", 2, 3,
         "field.header.stamp", "out of range"},
        {"stamps whose difference overflows",
         HEADER "1,1,-9223372036854775807,,a,b,0,0\n2,2,9223372036854775807,,a,b,0,0\n", 3, 3,
         "field.header.stamp", "too far from the first stamp"},
        {"header only", HEADER, 0, 0, "", "no samples"},
    };
    for (const MalformedCase& c : cases) testing::expect_read_error(c, LogFormat::rostopic);
}

TEST(RostopicLogReader, StampsFarApartStillConvertWithoutOverflow) {
    // 100 ns to INT64_MAX ns: the difference fits in int64 and converts to seconds.
    const PositionLog log = read_text(HEADER ROW "2,2,9223372036854775807,,a,b,0,0\n").log;
    EXPECT_EQ(log.time_s[1], static_cast<double>(9223372036854775807 - 100) / 1e9);
}

}  // namespace
}  // namespace estbench
