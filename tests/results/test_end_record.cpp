// The end record of per-run files: a whole file passes; every cut and every changed byte of a
// file is found, and a file without its record (old or cut before it) is refused.
#include "results/end_record.hpp"

#include "hashing/sha256.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

using testing::ScratchDir;
const std::string kBody =
    "estimator,params,status\n"
    "kalman,q=1,ok\n"
    "kalman,\"q=2,\nsecond line\",ok\n"
    "foaw,,timeout\n";

TEST(EndRecord, IsTheRowCountAndTheSha256OfTheBytesBefore) {
    // The digest of the body, computed here from the hashing library, not from end_record().
    EXPECT_EQ(end_record(kBody, 3), "#end,rows=3,sha256=" + sha256_hex(kBody + "#end,rows=3,sha256=") + "\n");
    const std::string whole = with_end_record(kBody, 3);
    const EndRecordCheck check = check_end_record(whole);
    EXPECT_TRUE(check.ok()) << check.problem;
    EXPECT_EQ(check.rows, 3u);
    EXPECT_EQ(check.body_bytes, kBody.size());
}

TEST(EndRecord, EveryTruncationIsFound) {
    const std::string whole = with_end_record(kBody, 3);
    for (std::size_t size = 0; size < whole.size(); ++size)
        EXPECT_FALSE(check_end_record(whole.substr(0, size)).ok()) << "cut to " << size << " bytes";
}

TEST(EndRecord, EveryChangedByteIsFound) {
    const std::string whole = with_end_record(kBody, 3);
    for (std::size_t at = 0; at < whole.size(); ++at) {
        std::string damaged = whole;
        damaged[at] = static_cast<char>(damaged[at] ^ 0x01);
        EXPECT_FALSE(check_end_record(damaged).ok()) << "byte " << at << " changed";
    }
    std::string longer = whole;
    longer.insert(kBody.size() - 1, "7");  // a digit added to the last row
    EXPECT_FALSE(check_end_record(longer).ok());
}

TEST(EndRecord, AFileWithoutOneOrWithAMalformedOneIsRefused) {
    EXPECT_FALSE(check_end_record(kBody).ok());
    EXPECT_FALSE(check_end_record("").ok());
    EXPECT_FALSE(check_end_record(kBody + "#end,rows=3\n").ok());
    EXPECT_FALSE(check_end_record(kBody + "#end,rows=x,sha256=" + sha256_hex(kBody) + "\n").ok());
    EXPECT_FALSE(check_end_record(kBody + "#end,rows=3,sha256=" + sha256_hex(kBody)).ok());  // no '\n'
}

TEST(EndRecord, FilesAreCheckedAndAnUnreadableOneIsAProblem) {
    ScratchDir dir;
    EXPECT_TRUE(check_end_record_file(dir.write("whole.csv", with_end_record(kBody, 3))).ok());
    EXPECT_FALSE(check_end_record_file(dir / "missing.csv").ok());
}

}  // namespace
}  // namespace estbench
