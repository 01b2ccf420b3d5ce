// CsvRows on files whose last line has no '\n', read through a line buffer that holds stale
// bytes, as a recycled allocation does. fccp's LineReader reads the byte after the data of an
// unterminated last line; when that stale byte was a '\n' it stepped past the data and the next
// read ran off its 48 MiB buffer (an out-of-bounds read found by fuzz_plain_csv, input
// "\n \0\0\0", fuzz/corpus/fuzz_plain_csv/unterminated_blank_line). This executable's
// operator new[] hands out that buffer pre-filled with '\n' to make the stale byte certain.
#include "input/csv_rows.hpp"
#include "input/read_position_log.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <new>

namespace {
constexpr std::size_t kLineBufferBytes = std::size_t(3) << 24;  // csv.h: new char[3*block_len]
constexpr std::size_t kStaleNewlineBytes = std::size_t(1) << 16;  // then zeros: no '\n' to stop at
}  // namespace

void* operator new[](std::size_t size) {
    void* p = std::malloc(size == 0 ? 1 : size);
    if (p == nullptr) throw std::bad_alloc();
    if (size == kLineBufferBytes) {
        std::memset(p, '\n', kStaleNewlineBytes);
        std::memset(static_cast<char*>(p) + kStaleNewlineBytes, 0, size - kStaleNewlineBytes);
    }
    return p;
}
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace estbench {
namespace {

using testing::ScratchDir;

TEST(CsvRows, AnUnterminatedLastLineEndsAtTheDataWhateverTheBufferHeld) {
    ScratchDir dir;
    CsvRows rows(dir.write("log.csv", "t,q1\n0,1.5"));
    std::vector<std::string_view> fields;
    ASSERT_TRUE(rows.next(fields));
    EXPECT_EQ(fields, (std::vector<std::string_view>{"t", "q1"}));
    ASSERT_TRUE(rows.next(fields));
    EXPECT_EQ(fields, (std::vector<std::string_view>{"0", "1.5"}));
    EXPECT_EQ(rows.line(), 2u);
    EXPECT_FALSE(rows.next(fields));
    EXPECT_FALSE(rows.next(fields));  // and stays at the end
}

TEST(CsvRows, TheFuzzFindingIsAnEmptyFileError) {
    ScratchDir dir;
    const auto file = dir.write("finding.csv", std::string("\n \0\0\0", 5));
    try {
        read_position_log(file, LogFormat::plain);
        FAIL() << "no LogReadError";
    } catch (const LogReadError& e) {
        EXPECT_NE(std::string(e.what()).find("the file is empty"), std::string::npos) << e.what();
    }
}

TEST(CsvRows, ATerminatedFileReadsTheSameAsAnUnterminatedOne) {
    ScratchDir dir;
    const auto with = read_position_log(dir.write("with.csv", "t,q1\n0,1\n0.5,2\n"), LogFormat::plain);
    const auto without = read_position_log(dir.write("without.csv", "t,q1\n0,1\n0.5,2"), LogFormat::plain);
    EXPECT_EQ(with.log.time_s, without.log.time_s);
    EXPECT_EQ(with.log.time_s, (std::vector<double>{0.0, 0.5}));
    EXPECT_EQ(with.log.position_rad.data, without.log.position_rad.data);
}

}  // namespace
}  // namespace estbench
