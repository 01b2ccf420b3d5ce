#include "report/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <unistd.h>

namespace estbench {

namespace {

// A name no other writer uses: this host's name, this process's id and a per-process counter
// (host and pid let a cleaner shared by several hosts tell a dead writer's leftover from a live
// writer's file: runner/temporary_files.hpp).
std::filesystem::path temporary_name(const std::filesystem::path& target) {
    static std::atomic<unsigned> counter{0};
    char host[256] = {};
    if (::gethostname(host, sizeof host - 1) != 0) host[0] = '\0';
    const std::string suffix = ".tmp-" + std::string(host) + "-" + std::to_string(::getpid()) + "-" +
                               std::to_string(counter.fetch_add(1));
    return target.parent_path() / ("." + target.filename().string() + suffix);
}

}  // namespace

AtomicFileWriter::AtomicFileWriter(std::filesystem::path target) : target_(std::move(target)) {
    if (target_.filename().empty())
        throw ReportWriteError("cannot write '" + target_.string() + "': not a file name");
    std::error_code error;
    const auto status = std::filesystem::status(target_, error);  // follows symbolic links
    if (std::filesystem::is_directory(status))
        throw ReportWriteError("cannot write '" + target_.string() + "': it is a folder");
    const bool exists = std::filesystem::exists(status);
    const bool direct = exists && !std::filesystem::is_regular_file(status);
    target_final_ = target_;
    const bool is_link = std::filesystem::is_symlink(std::filesystem::symlink_status(target_, error));
    if (exists && !direct && is_link) {
        const auto resolved = std::filesystem::canonical(target_, error);
        if (!error) target_final_ = resolved;
    }
    if (!direct) temporary_ = temporary_name(target_final_);
    file_ = std::fopen(direct ? target_.c_str() : temporary_.c_str(), "wb");
    if (file_ == nullptr) {
        const int saved = errno;
        throw ReportWriteError("cannot write '" + target_.string() + "': " + std::strerror(saved));
    }
}

AtomicFileWriter::~AtomicFileWriter() {
    if (committed_) return;
    if (file_ != nullptr) std::fclose(file_);
    std::error_code ignored;
    if (!temporary_.empty()) std::filesystem::remove(temporary_, ignored);
}

void AtomicFileWriter::fail(const std::string& what, int error_number) {
    if (file_ != nullptr) std::fclose(file_);
    file_ = nullptr;
    std::error_code ignored;
    if (!temporary_.empty()) std::filesystem::remove(temporary_, ignored);
    throw ReportWriteError("cannot write '" + target_.string() + "': " + what +
                           (error_number != 0 ? std::string(": ") + std::strerror(error_number)
                                              : std::string()));
}

void AtomicFileWriter::write(std::string_view text) {
    if (file_ == nullptr) fail("the file was already committed", 0);
    if (text.empty()) return;
    if (std::fwrite(text.data(), 1, text.size(), file_) != text.size()) fail("write failed", errno);
}

void AtomicFileWriter::commit() {
    if (file_ == nullptr) fail("the file was already committed", 0);
    const bool flushed = std::fflush(file_) == 0;
    const int flush_error = errno;
    std::FILE* file = file_;
    file_ = nullptr;
    if (std::fclose(file) != 0 || !flushed) fail("write failed", flushed ? errno : flush_error);
    if (temporary_.empty()) {  // written directly
        committed_ = true;
        return;
    }
    std::error_code error;
    std::filesystem::rename(temporary_, target_final_, error);
    if (error) fail("cannot rename the temporary file into place (" + error.message() + ")", 0);
    committed_ = true;
}

void write_file_atomically(const std::filesystem::path& target, std::string_view content) {
    AtomicFileWriter writer(target);
    writer.write(content);
    writer.commit();
}

}  // namespace estbench
