// The tuned leaderboard and the robustness table as data (computed by tuned_leaderboard.hpp,
// written by core/report/tuned_leaderboard_csv.hpp). Header-only plain data.
#pragma once

#include "results/statistics.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace estbench {

// One tuned configuration scored on one scenario's held-out seeds.
struct TunedEntry {
    std::string scenario;  // the scored scenario
    double rate_hz = 0.0;
    std::string sensor;
    bool causal = true;
    std::string protocol;     // tuned_all, tuned_self, loso, lo_sensor, lo_rate
    std::size_t rank = 0;     // by vel_rmse within (scenario, rate, sensor, protocol, source, causal); 0: unscored
    std::string estimator;
    std::string params;       // every parameter, canonical text
    std::string at_bound;     // "" or the end of its search range it sits at, and why
    std::string objective;    // the search that chose it: all, self:<s>, loso:<s>, lo_sensor:<x>, lo_rate:<r>
    std::string trained_on;   // training scenarios, "a+b"; a transfer's source cell first: "100 Hz jaco2_encoder: a+b"
    std::string training_seeds;  // "101 102 103"
    std::string held_out_seeds;  // "1 2 ... 10"
    std::string search_space;    // "q=log[1e-06,1000]", "none"
    std::string tuning_metric;   // vel_rmse, ...
    std::string across_scenarios;  // geometric, arithmetic: how the training scenarios were combined
    double training_value = 0.0; // the objective at the choice, on the training seeds
    std::size_t evaluations = 0; // optimizer evaluations of this objective
    std::size_t runs = 0;        // held-out runs with a result (one per seed)
    std::size_t failed = 0;      // of those, not ok
    std::vector<MeanWithInterval> metrics;  // over held-out seeds x joints, metric_columns() order
    double ns_per_sample_median = 0.0;      // host-dependent
    std::string note;            // why the job failed, when it did
};

// Per estimator and cell: the held-out velocity RMSE with parameters tuned on the scored
// scenario itself against parameters from the other scenarios (and from all of them), and
// with the tuned_all parameters of the other sensors at this rate and of the neighbouring
// rates with this sensor, against this cell's own tuned_all.
struct TransferLoss {
    std::size_t sources = 0;     // cells the parameters came from (0: none, the rest NaN)
    double worst_vel_rmse = 0.0;
    double median_loss = 0.0;    // median over sources of vel_rmse / all_vel_rmse - 1
    double worst_loss = 0.0;
    std::string worst_source;    // the sensor's name, or the rate
};

struct RobustnessRow {
    double rate_hz = 0.0;
    std::string sensor;
    std::string estimator;
    std::string scenario;
    double self_vel_rmse = 0.0;  // tuned_self, held out
    double loso_vel_rmse = 0.0;  // loso, held out
    double all_vel_rmse = 0.0;   // tuned_all, held out
    double loso_loss = 0.0;      // loso / self - 1: precision lost to tuning on other motions
    double all_loss = 0.0;       // all / self - 1
    TransferLoss lo_sensor;      // parameters of each other sensor at this rate
    TransferLoss lo_rate;        // parameters of each neighbouring rate, same sensor
};

}  // namespace estbench
