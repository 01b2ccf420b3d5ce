// How fast the ground truth is made: a 10 s pick-and-place motion of the Jaco2 (minimum-jerk
// joint moves at up to ~90 % of the speed limits, 0.3 kg grasped at 3.5 s and released at 8.1 s),
// simulated with the default options and its truth reported at 1 kHz and 10 kHz, with u-dot at
// every report computed from the state by ChainDynamics (the default, u_dot:0), realized by
// Simbody (u_dot:1, the reference) or interpolated between realized step ends (u_dot:2). The
// counter x_real_time is simulated seconds per wall-clock second.
#include "robot/robot_description.hpp"
#include "sim/simulation.hpp"
#include "trajectory/joint_segment_trajectory.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace estbench {
namespace {

std::vector<double> plus(std::vector<double> q, const std::vector<double>& d) {
    for (std::size_t j = 0; j < q.size(); ++j) q[j] += d[j];
    return q;
}

struct PickAndPlace {
    RobotDescription robot = load_robot_description(ESTBENCH_SOURCE_DIR "/robots/jaco2/j2n6s300.urdf",
                                                    ESTBENCH_SOURCE_DIR "/robots/jaco2/j2n6s300_actuators.yaml");
    std::vector<double> home = robot.home_q_rad;
    std::vector<double> above_pick = plus(home, {0.6, -0.3, 0.4, 0.0, 0.3, 0.5});
    std::vector<double> pick = plus(above_pick, {0.0, -0.15, -0.2, 0.0, 0.1, 0.0});
    std::vector<double> above_place = plus(home, {0.0, -0.3, 0.4, 0.3, 0.3, -0.2});
    std::vector<double> place = plus(above_place, {0.0, -0.15, -0.2, 0.0, 0.1, 0.0});
    JointSegmentTrajectory reference{home,
                                     {{above_pick, 2.0},
                                      {pick, 1.0},
                                      {pick, 1.0},  // grasp at 3.5 s
                                      {above_pick, 1.0},
                                      {above_place, 2.0},
                                      {place, 0.7},
                                      {place, 0.8},  // release at 8.1 s
                                      {home, 1.5}}};
};

void BM_SimulatePickAndPlace(benchmark::State& state) {
    static const PickAndPlace motion;
    SimulationOptions options;
    options.report_rate_hz = double(state.range(0));
    constexpr AccelerationReports modes[] = {AccelerationReports::realized, AccelerationReports::realized_by_simbody,
                                             AccelerationReports::interpolated};
    options.acceleration_reports = modes[state.range(1)];
    options.payload = PayloadSpec{};
    options.payload_events = {{3.5, true}, {8.1, false}};
    double wall_s = 0.0, simulated_s = 0.0, speed_ratio = 0.0, torque_ratio = 0.0;
    long steps = 0;
    std::size_t reports = 0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        const SimulationResult result = simulate(motion.robot, motion.reference, options);
        wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        simulated_s += result.truth.time_s.back();
        steps = result.integrator_steps;
        reports = result.truth.sample_count();
        benchmark::DoNotOptimize(result.truth.acceleration_rad_s2.data.data());
        state.PauseTiming();
        for (std::size_t k = 0; k < reports; ++k)
            for (std::size_t j = 0; j < motion.robot.joint_count(); ++j) {
                const JointDescription& joint = motion.robot.joints[j];
                speed_ratio = std::max(speed_ratio, std::abs(result.truth.velocity_rad_s.at(k, j)) / joint.velocity_limit_rad_s);
                torque_ratio = std::max(torque_ratio, std::abs(result.applied_torque_nm.at(k, j)) / joint.peak_torque_nm);
            }
        state.ResumeTiming();
    }
    state.counters["x_real_time"] = simulated_s / wall_s;
    state.counters["integrator_steps"] = double(steps);
    state.counters["reports"] = double(reports);
    // How hard the motion drives the arm: max over joints of |qd| / speed limit, |tau| / peak.
    state.counters["peak_speed_of_limit"] = speed_ratio;
    state.counters["peak_torque_of_peak"] = torque_ratio;
}
BENCHMARK(BM_SimulatePickAndPlace)
    ->ArgNames({"report_hz", "u_dot"})
    ->ArgsProduct({{1000, 10000}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace
}  // namespace estbench

BENCHMARK_MAIN();
