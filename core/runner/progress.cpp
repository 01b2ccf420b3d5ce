#include "runner/progress.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdio>

namespace estbench {

namespace {
constexpr std::size_t kFailuresLogged = 20;  // one line each; the rest are in runs.csv
}

std::string clock_text(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return "?";
    const long s = std::lround(seconds);
    char text[32];
    if (s >= 3600)
        std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%ld:%02ld", s / 60, s % 60);
    return text;
}

ProgressReporter::ProgressReporter(std::size_t runs, std::size_t cells, bool to_terminal)
    : runs_total_(runs), cells_total_(cells), terminal_(to_terminal),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

std::string ProgressReporter::summary() const {
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double left = runs_done_ == 0 ? NAN
                                        : elapsed / static_cast<double>(runs_done_) *
                                              static_cast<double>(runs_total_ - runs_done_);
    char text[200];
    std::snprintf(text, sizeof text, "%zu/%zu runs (%zu failed), %zu/%zu cells, %s elapsed, ~%s left",
                  runs_done_, runs_total_, runs_failed_, cells_done_, cells_total_,
                  clock_text(elapsed).c_str(), clock_text(left).c_str());
    return text;
}

void ProgressReporter::clear_line() {
    if (terminal_ && line_drawn_) {
        std::fputs("\r\033[K", stderr);
        line_drawn_ = false;
    }
}

void ProgressReporter::draw(bool force) {
    const auto now = std::chrono::steady_clock::now();
    const auto since = now - last_draw_;
    if (terminal_) {
        if (!force && since < std::chrono::milliseconds(100)) return;
        constexpr int kWidth = 30;
        const double share = runs_total_ == 0 ? 1.0 : double(runs_done_) / double(runs_total_);
        const int filled = static_cast<int>(share * kWidth);
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar += std::string(static_cast<std::size_t>(kWidth - filled), '.');
        std::fprintf(stderr, "\r\033[K[%s] %s", bar.c_str(), summary().c_str());
        std::fflush(stderr);
        line_drawn_ = true;
    } else {
        if (!force && since < std::chrono::seconds(10)) return;
        spdlog::info("{}", summary());
    }
    last_draw_ = now;
}

void ProgressReporter::run_finished(RunStatus status, const std::string& label,
                                    const std::string& message) {
    ++runs_done_;
    if (status != RunStatus::ok) {
        ++runs_failed_;
        if (failures_logged_ < kFailuresLogged) {
            clear_line();
            spdlog::warn("{}: {}{}{}", label, run_status_name(status), message.empty() ? "" : ": ",
                         message);
            if (++failures_logged_ == kFailuresLogged)
                spdlog::warn("further failures are not logged one by one; see runs.csv");
        }
    }
    draw(false);
}

void ProgressReporter::cell_finished() {
    ++cells_done_;
    draw(false);
}

void ProgressReporter::note(const std::string& text) {
    clear_line();
    spdlog::info("{}", text);
    if (terminal_) draw(true);
}

void ProgressReporter::tick() { draw(false); }

void ProgressReporter::finish() {
    if (terminal_) {
        draw(true);
        std::fputs("\n", stderr);
        line_drawn_ = false;
    } else {
        spdlog::info("{}", summary());
    }
}

}  // namespace estbench
