// Writes a file so that readers see either the old file or the complete new one, never half:
// the content goes to a temporary file in the same folder, which is renamed over the target
// only after everything was written and closed without error. A symbolic link is followed, so
// the file it points to is replaced, not the link. A target that exists but is not a regular
// file (a pipe, /dev/stdout, a device) is written directly: it cannot be replaced, and must
// not be.
#pragma once

#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace estbench {

// An output file could not be written; what() names the file and the reason.
class ReportWriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class AtomicFileWriter {
public:
    // Creates the temporary file next to `target`. Throws ReportWriteError.
    explicit AtomicFileWriter(std::filesystem::path target);
    // Without commit(), removes the temporary file and leaves the target untouched.
    ~AtomicFileWriter();
    AtomicFileWriter(const AtomicFileWriter&) = delete;
    AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

    // Appends text. Throws ReportWriteError.
    void write(std::string_view text);
    // Closes the temporary file and renames it onto the target. Throws ReportWriteError.
    void commit();

    const std::filesystem::path& target() const { return target_; }

private:
    [[noreturn]] void fail(const std::string& what, int error_number);
    std::filesystem::path target_;
    std::filesystem::path target_final_;  // the file replaced: target_, or where its link points
    std::filesystem::path temporary_;  // empty when writing directly to a non-regular file
    std::FILE* file_ = nullptr;
    bool committed_ = false;
};

// Writes the whole content atomically. Throws ReportWriteError.
void write_file_atomically(const std::filesystem::path& target, std::string_view content);

}  // namespace estbench
