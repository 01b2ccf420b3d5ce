// Progress of a matrix run: a one-line bar redrawn in place on a terminal (runs and cells done,
// failures, time left), plain log lines (spdlog) every few seconds otherwise.
#pragma once

#include "results/run_status.hpp"

#include <chrono>
#include <cstddef>
#include <string>

namespace estbench {

class ProgressReporter {
public:
    // `to_terminal`: draw the bar (use isatty(stderr)). Counts are of the runs still to do.
    ProgressReporter(std::size_t runs, std::size_t cells, bool to_terminal);

    void run_finished(RunStatus status, const std::string& label, const std::string& message);
    void cell_finished();
    // A line that must not be overdrawn by the bar (e.g. "simulating the truth of ...").
    void note(const std::string& text);
    // Redraws if due; call regularly.
    void tick();
    void finish();

    std::size_t runs_done() const { return runs_done_; }
    std::size_t runs_failed() const { return runs_failed_; }

private:
    void draw(bool force);
    void clear_line();
    std::string summary() const;

    std::size_t runs_total_, cells_total_;
    std::size_t runs_done_ = 0, runs_failed_ = 0, cells_done_ = 0;
    std::size_t failures_logged_ = 0;
    bool terminal_;
    bool line_drawn_ = false;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

// "1:05", "12:00:03"
std::string clock_text(double seconds);

}  // namespace estbench
