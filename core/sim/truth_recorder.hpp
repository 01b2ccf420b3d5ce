// Internal to core/sim: writes one report row (truth, torque, reference, energy) in place into a
// SimulationResult sized for every report up front.
#pragma once

#include "sim/simulation.hpp"

#include <vector>

namespace estbench::sim_detail {

struct ReportRow {
    double t_s = 0.0;
    const double* q_rad = nullptr;
    const double* u_rad_s = nullptr;
    const double* udot_rad_s2 = nullptr;
    const double* torque_nm = nullptr;  // null: no control (zeros)
    double energy_j = 0.0;
};

class TruthRecorder {
public:
    TruthRecorder(SimulationResult& result, const ReferenceTrajectory& reference, std::size_t joints,
                  std::size_t reports, bool energy);
    bool wants_energy() const { return !result_.mechanical_energy_j.empty(); }
    void write(std::size_t k, const ReportRow& row);

private:
    SimulationResult& result_;
    const ReferenceTrajectory& reference_;
    std::size_t n_;
    std::vector<double> q_ref_, qd_ref_, qdd_ref_;
};

}  // namespace estbench::sim_detail
