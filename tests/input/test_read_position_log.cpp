// read_position_log: the format is recognised from the header (or forced), and files that are
// missing, folders, binary or of neither format give a LogReadError, never a crash.
#include "input/log_test_support.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

namespace estbench {
namespace {

using testing::ScratchDir;

const std::string kFixtures = ESTBENCH_SOURCE_DIR "/tests/fixtures/input/";

std::string error_of(const std::filesystem::path& file, LogFormat format = LogFormat::automatic) {
    try {
        read_position_log(file, format);
    } catch (const LogReadError& e) {
        return e.what();
    }
    return "(no LogReadError)";
}

TEST(ReadPositionLog, DetectsEachFormatFromItsHeader) {
    EXPECT_EQ(read_position_log(kFixtures + "plain_ramp.csv").format, LogFormat::plain);
    EXPECT_EQ(read_position_log(kFixtures + "rostopic_gap.csv").format, LogFormat::rostopic);
}

TEST(ReadPositionLog, AForcedFormatThatDoesNotMatchSaysWhatItExpected) {
    const std::string as_plain = error_of(kFixtures + "rostopic_gap.csv", LogFormat::plain);
    EXPECT_NE(as_plain.find("line 1, column 1 (%time): expected the column 't'"), std::string::npos)
        << as_plain;
    const std::string as_rostopic = error_of(kFixtures + "plain_ramp.csv", LogFormat::rostopic);
    EXPECT_NE(as_rostopic.find("line 1, column 1 (t): expected the column '%time' first"),
              std::string::npos)
        << as_rostopic;
}

TEST(ReadPositionLog, AnUnknownHeaderNamesBothFormats) {
    ScratchDir dir;
    const auto file = dir.write("log.csv", "time_s,joint1\n0,1\n");
    const std::string message = error_of(file);
    EXPECT_EQ(message.rfind(file.string() + ": line 1, column 1 (time_s): unrecognised header", 0),
              0u)
        << message;
    EXPECT_NE(message.find("t,q1,...,qN"), std::string::npos) << message;
    EXPECT_NE(message.find("rostopic echo -p"), std::string::npos) << message;
}

TEST(ReadPositionLog, AMissingFileOrAFolderIsAnErrorNamingIt) {
    ScratchDir dir;
    EXPECT_EQ(error_of(dir / "absent.csv"), (dir / "absent.csv").string() + ": no such file");
    EXPECT_EQ(error_of(dir.path()), dir.path().string() + ": is a folder, expected a CSV file");
}

TEST(ReadPositionLog, ABinaryFileIsAnErrorNotACrash) {
    // A real ELF shared library: NUL bytes, no newlines where a CSV has them.
    const std::string message = error_of(ESTBENCH_PLUGIN_DIR "/finite_difference.so");
    EXPECT_NE(message.find("unrecognised header"), std::string::npos) << message;
    ScratchDir dir;
    std::string bytes;
    for (int i = 0; i < 4096; ++i) bytes += static_cast<char>((i * 7919) % 256);
    EXPECT_NE(error_of(dir.write("noise.csv", bytes)), "(no LogReadError)");
}

TEST(ReadPositionLog, AnUnreadableFileIsAnError) {
    if (::geteuid() == 0) GTEST_SKIP() << "root reads any file";
    ScratchDir dir;
    const auto file = dir.write("secret.csv", "t,q1\n0,1\n");
    std::filesystem::permissions(file, std::filesystem::perms::none);
    EXPECT_NE(error_of(file).find("cannot be opened: Permission denied"), std::string::npos)
        << error_of(file);
}

TEST(LogFormatNames, RoundTrip) {
    for (LogFormat f : {LogFormat::automatic, LogFormat::plain, LogFormat::rostopic,
                        LogFormat::rosbag})
        EXPECT_EQ(parse_log_format(log_format_name(f)), f);
    EXPECT_FALSE(parse_log_format("csv"));
}

}  // namespace
}  // namespace estbench
