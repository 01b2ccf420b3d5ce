#include "sim/truth_recorder.hpp"

#include <algorithm>
#include <cmath>

namespace estbench::sim_detail {

TruthRecorder::TruthRecorder(SimulationResult& result, const ReferenceTrajectory& reference, std::size_t joints,
                             std::size_t reports, bool energy)
    : result_(result), reference_(reference), n_(joints), q_ref_(joints), qd_ref_(joints), qdd_ref_(joints) {
    result.truth.time_s.assign(reports, 0.0);
    for (JointMatrix* m : {&result.truth.position_rad, &result.truth.velocity_rad_s, &result.truth.acceleration_rad_s2,
                           &result.applied_torque_nm, &result.reference_q_rad}) {
        m->joint_count = n_;
        m->data.assign(reports * n_, 0.0);
    }
    if (energy) result.mechanical_energy_j.assign(reports, 0.0);
}

void TruthRecorder::write(std::size_t k, const ReportRow& row) {
    const std::size_t at = k * n_;
    result_.truth.time_s[k] = row.t_s;
    std::copy(row.q_rad, row.q_rad + n_, &result_.truth.position_rad.data[at]);
    std::copy(row.u_rad_s, row.u_rad_s + n_, &result_.truth.velocity_rad_s.data[at]);
    std::copy(row.udot_rad_s2, row.udot_rad_s2 + n_, &result_.truth.acceleration_rad_s2.data[at]);
    if (row.torque_nm) std::copy(row.torque_nm, row.torque_nm + n_, &result_.applied_torque_nm.data[at]);
    reference_.evaluate(row.t_s, q_ref_.data(), qd_ref_.data(), qdd_ref_.data());
    std::copy(q_ref_.begin(), q_ref_.end(), &result_.reference_q_rad.data[at]);
    for (std::size_t j = 0; j < n_; ++j)
        result_.max_tracking_error_rad = std::max(result_.max_tracking_error_rad, std::abs(row.q_rad[j] - q_ref_[j]));
    if (wants_energy()) result_.mechanical_energy_j[k] = row.energy_j;
}

}  // namespace estbench::sim_detail
