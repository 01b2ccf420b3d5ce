// What a tuning job produces, as data, and the one-line text form in which its worker process
// reports each piece to the parent through its pipe (tab-separated; notes never hold a tab or a
// newline). The parent keeps the measurements of a worker that died, so that a restarted
// worker replays them instead of running the plugin again: the search continues exactly where
// it stopped, and the evaluation that killed the worker scores kFailedObjective with a note.
#pragma once

#include "tuning/training_evaluation.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace estbench {

// One training measurement: a parameter point on one scenario's training logs.
struct Measurement {
    std::size_t index = 0;     // the job's measurement counter (cache misses, in order)
    std::size_t scenario = 0;  // matrix scenario index
    ObjectiveValue value;
};

// One optimizer evaluation of one objective (the search's history).
struct HistoryRecord {
    std::string objective;     // "all", "self:<scenario>", "loso:<scenario>"
    std::string phase;         // "global" (shared DIRECT phase) or "local" (BOBYQA); after
                               // the n-th widening of its range "widened<n>_global" / "_local"
    std::size_t evaluation = 0;  // 1-based within the objective
    std::string params;        // every parameter, canonical text
    double value = 0.0;        // the objective
    std::string per_scenario;  // "pick_and_place=0.09;chirp=0.12": the training scenarios' values
    std::string note;          // why a measurement failed, if one did
};

// The configuration an objective chose: its lowest value over the objective's evaluations.
struct ChosenConfiguration {
    std::string objective;
    std::vector<double> parameter_values;  // the plugin's declared order
    std::string params;
    double training_value = 0.0;
    std::size_t evaluations = 0;
    std::string search_space;  // the range it was chosen in (widened, if it was): "q=log[1e-06,1000]"
    std::string at_bound;      // "" or which end it sits at and why (bound_widening.hpp)
};

std::string measurement_line(const Measurement& m);
std::string begin_measurement_line(std::size_t index, std::size_t scenario);
std::string history_line(const HistoryRecord& r);
std::string chosen_line(const ChosenConfiguration& c);
std::string begin_held_out_line(const std::string& run_id);
std::string end_held_out_line(const std::string& run_id);
inline constexpr const char* kJobDoneLine = "END";

// One parsed line; `kind` is the line's first field ("M", "B", "R", "C", "H", "h", "END").
struct ReportLine {
    std::string kind;
    Measurement measurement;          // M, B (index, scenario)
    HistoryRecord history;            // R
    ChosenConfiguration chosen;       // C
    std::string run_id;               // H, h
};

// nullopt for a line that is not one of these (e.g. an exception's text).
std::optional<ReportLine> parse_report_line(const std::string& line);

// A note safe inside a line: tabs and newlines become spaces.
std::string one_line(std::string text);

}  // namespace estbench
