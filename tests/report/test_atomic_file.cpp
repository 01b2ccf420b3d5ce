// AtomicFileWriter: the target holds either its old content or the complete new content, and
// no temporary file is left behind, whether the write is committed, abandoned or fails.
#include "report/atomic_file.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <thread>

namespace estbench {
namespace {

using testing::read_text;
using testing::ScratchDir;

std::size_t files_in(const std::filesystem::path& folder) {
    std::size_t n = 0;
    for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(folder)) ++n;
    return n;
}

TEST(AtomicFile, WritesTheContentAndLeavesOnlyTheTarget) {
    ScratchDir dir;
    write_file_atomically(dir / "out.csv", "a,b\n1,2\n");
    EXPECT_EQ(read_text(dir / "out.csv"), "a,b\n1,2\n");
    EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(AtomicFile, ReplacesAnExistingFileOnlyOnCommit) {
    ScratchDir dir;
    const auto target = dir.write("out.csv", "old\n");
    {
        AtomicFileWriter writer(target);
        writer.write("new, half written");
        EXPECT_EQ(read_text(target), "old\n");  // readers still see the old file
    }  // abandoned without commit
    EXPECT_EQ(read_text(target), "old\n");
    EXPECT_EQ(files_in(dir.path()), 1u);
    AtomicFileWriter writer(target);
    writer.write("new\n");
    writer.commit();
    EXPECT_EQ(read_text(target), "new\n");
    EXPECT_EQ(files_in(dir.path()), 1u);
}

TEST(AtomicFile, AMissingFolderIsAnErrorNamingTheFile) {
    ScratchDir dir;
    const auto target = dir / "no" / "such" / "folder" / "out.csv";
    try {
        write_file_atomically(target, "x");
        FAIL() << "no ReportWriteError";
    } catch (const ReportWriteError& e) {
        EXPECT_EQ(std::string(e.what()),
                  "cannot write '" + target.string() + "': No such file or directory");
    }
}

TEST(AtomicFile, AFolderAsTargetIsAnError) {
    ScratchDir dir;
    EXPECT_THROW(write_file_atomically(dir.path(), "x"), ReportWriteError);
    std::filesystem::create_directory(dir / "sub");
    EXPECT_THROW(write_file_atomically(dir / "sub", "x"), ReportWriteError);
    EXPECT_TRUE(std::filesystem::is_directory(dir / "sub"));
}

TEST(AtomicFile, ASymbolicLinkKeepsPointingAtTheNewContent) {
    ScratchDir dir;
    const auto real = dir.write("real.csv", "old\n");
    std::filesystem::create_symlink(real, dir / "link.csv");
    write_file_atomically(dir / "link.csv", "new\n");
    EXPECT_TRUE(std::filesystem::is_symlink(dir / "link.csv"));
    EXPECT_EQ(read_text(real), "new\n");
    EXPECT_EQ(files_in(dir.path()), 2u);
}

TEST(AtomicFile, APipeIsWrittenDirectlyAndStaysAPipe) {
    // A non-regular target (a pipe, /dev/stdout) cannot be replaced by a rename, and must not
    // be: the writer streams into it.
    ScratchDir dir;
    const auto pipe = dir / "pipe";
    ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
    std::string received;
    std::thread reader([&] { received = read_text(pipe); });
    write_file_atomically(pipe, "streamed\n");
    reader.join();
    EXPECT_EQ(received, "streamed\n");
    EXPECT_EQ(std::filesystem::status(pipe).type(), std::filesystem::file_type::fifo);
    EXPECT_EQ(files_in(dir.path()), 1u);
}

}  // namespace
}  // namespace estbench
