// Plain time series of joint kinematics, shared by every module: the truth, the measured log,
// and an estimator's output. Row-major: value(sample, joint) = data[sample * joint_count + joint].
// C++17-compatible, since the Simbody files (compiled as C++17) include it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#if __cplusplus >= 202002L
#include <span>
#endif
#include <vector>

namespace estbench {

// Samples x joints of one quantity, row-major.
struct JointMatrix {
    std::size_t joint_count = 0;
    std::vector<double> data;

    std::size_t sample_count() const { return joint_count == 0 ? 0 : data.size() / joint_count; }
    double at(std::size_t sample, std::size_t joint) const {
        return data[sample * joint_count + joint];
    }
    const double* row_data(std::size_t sample) const { return data.data() + sample * joint_count; }
    // Appends one sample: joint_count values.
    void append(const double* values) { data.insert(data.end(), values, values + joint_count); }
#if __cplusplus >= 202002L
    std::span<const double> row(std::size_t sample) const { return {row_data(sample), joint_count}; }
#endif
    // One joint's column as a vector (copies).
    std::vector<double> column(std::size_t joint) const {
        std::vector<double> out(sample_count());
        for (std::size_t k = 0; k < out.size(); ++k) out[k] = at(k, joint);
        return out;
    }
};

// Positions as a sensor delivers them: what an estimator sees. Dropped samples are absent;
// missed_samples[k] counts the samples known to be lost just before sample k (0 if unknown).
struct PositionLog {
    std::vector<std::string> joint_names;  // q1..qN unless the source names them
    std::vector<double> time_s;            // strictly increasing
    JointMatrix position_rad;
    std::vector<std::uint32_t> missed_samples;
    // The true sampling instants, when a sensor's stamp model makes time_s (the stamps the
    // estimator is given) differ from them; empty otherwise. The scoring uses these.
    std::vector<double> sample_time_s;

    std::size_t joint_count() const { return position_rad.joint_count; }
    std::size_t sample_count() const { return time_s.size(); }
};

// Position, velocity and acceleration over time: the simulator's truth, or an estimator's
// output. Variance matrices are empty unless the source reports variances.
struct KinematicSeries {
    std::vector<std::string> joint_names;
    std::vector<double> time_s;
    JointMatrix position_rad;
    JointMatrix velocity_rad_s;
    JointMatrix acceleration_rad_s2;
    JointMatrix position_variance;      // rad^2
    JointMatrix velocity_variance;      // (rad/s)^2
    JointMatrix acceleration_variance;  // (rad/s^2)^2

    std::size_t joint_count() const { return position_rad.joint_count; }
    std::size_t sample_count() const { return time_s.size(); }
    bool has_variances() const { return !velocity_variance.data.empty(); }
};

// Joint names q1..qN.
inline std::vector<std::string> default_joint_names(std::size_t joint_count) {
    std::vector<std::string> names;
    for (std::size_t j = 0; j < joint_count; ++j) names.push_back("q" + std::to_string(j + 1));
    return names;
}

}  // namespace estbench
