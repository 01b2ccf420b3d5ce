// runs.csv: one row per estimator configuration x scenario x rate x sensor x seed x joint.
// The header is fixed (docs/running-a-matrix.md, "The run folder schema"; a golden test checks it). A run's own
// result file (runs/<id>.csv) has the same header, so runs.csv is their concatenation.
#pragma once

#include "results/run_row.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace estbench {

// The header line, without the newline.
std::string runs_csv_header();

// Header and rows, each line ending in '\n'.
std::string runs_csv_text(const std::vector<RunRow>& rows);

// A run's own result file (runs/<id>.csv): runs_csv_text(rows) and its end record
// (results/end_record.hpp), so that a cut or changed file is refused rather than used.
std::string run_result_text(const std::vector<RunRow>& rows);

// Writes runs_csv_text(rows) atomically. Throws ReportWriteError.
void write_runs_csv(const std::filesystem::path& file, const std::vector<RunRow>& rows);

}  // namespace estbench
