// The truth writer (core/report/truth_csv): the estimates schema without variances.
#include "report/truth_csv.hpp"
#include "cli_run.hpp"
#include "scenario_files.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace estbench {
namespace {

KinematicSeries one_joint_truth() {
    KinematicSeries truth;
    truth.joint_names = {"q1"};
    truth.time_s = {0.0, 0.5};
    for (JointMatrix* m : {&truth.position_rad, &truth.velocity_rad_s, &truth.acceleration_rad_s2})
        m->joint_count = 1;
    truth.position_rad.data = {1.0, 1.25};
    truth.velocity_rad_s.data = {0.0, 0.75};
    truth.acceleration_rad_s2.data = {3.0, -1e-3};
    return truth;
}

TEST(TruthCsv, WritesPositionsVelocitiesAccelerations) {
    const auto file = test::test_output_dir("truth_csv") / "truth.csv";
    write_truth_csv(file, one_joint_truth());
    EXPECT_EQ(test::read_text(file), "t,q1,qd1,qdd1\n0,1,0,3\n0.5,1.25,0.75,-0.001\n");
}

TEST(TruthCsv, ATruthHasNoVariances) {
    KinematicSeries truth = one_joint_truth();
    truth.velocity_variance = truth.velocity_rad_s;
    truth.acceleration_variance = truth.acceleration_rad_s2;
    EXPECT_THROW(write_truth_csv(test::test_output_dir("truth_csv") / "bad.csv", truth), std::invalid_argument);
}

}  // namespace
}  // namespace estbench
