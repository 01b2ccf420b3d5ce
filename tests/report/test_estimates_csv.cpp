// The estimates CSV: its exact header (with and without variances), rows that read back as the
// same doubles, and the same bytes for the same estimates.
#include "report/estimates_csv.hpp"
#include "report/number_text.hpp"
#include "results/end_record.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace estbench {
namespace {

using testing::read_text;
using testing::ScratchDir;

KinematicSeries two_joints(bool with_variances) {
    KinematicSeries s;
    s.joint_names = {"a", "b"};
    s.time_s = {0.0, 0.1};
    for (JointMatrix* m : {&s.position_rad, &s.velocity_rad_s, &s.acceleration_rad_s2,
                           &s.position_variance, &s.velocity_variance, &s.acceleration_variance})
        m->joint_count = 2;
    s.position_rad.data = {1.0, -2.0, 1.0 / 3.0, 1e-300};
    s.velocity_rad_s.data = {0.0, 0.0, 10.0, -0.25};
    s.acceleration_rad_s2.data = {0.0, 0.0, 0.0, 12345.678};
    if (with_variances) {
        s.position_variance.data = {9, 9, 9, 9};  // not written: the format has no q_var
        s.velocity_variance.data = {1.0, 2.0, 0.5, 0.125};
        s.acceleration_variance.data = {3.0, 4.0, 2e-12, 7.0};
    }
    return s;
}

TEST(EstimatesCsv, HeaderNamesPositionsVelocitiesAccelerationsThenVariances) {
    EXPECT_EQ(estimates_csv_header(2, false), "t,q1,q2,qd1,qd2,qdd1,qdd2");
    EXPECT_EQ(estimates_csv_header(2, true),
              "t,q1,q2,qd1,qd2,qdd1,qdd2,qd1_var,qd2_var,qdd1_var,qdd2_var");
    EXPECT_EQ(estimates_csv_header(1, false), "t,q1,qd1,qdd1");
}

TEST(EstimatesCsv, WritesRowsWithShortestRoundTripNumbers) {
    ScratchDir dir;
    write_estimates_csv(dir / "e.csv", two_joints(false));
    EXPECT_EQ(read_text(dir / "e.csv"),
              "t,q1,q2,qd1,qd2,qdd1,qdd2\n"
              "0,1,-2,0,0,0,0\n"
              "0.1,0.3333333333333333,1e-300,10,-0.25,0,12345.678\n");
}

TEST(EstimatesCsv, WritesVarianceColumnsWhenTheSeriesHasThem) {
    ScratchDir dir;
    write_estimates_csv(dir / "e.csv", two_joints(true));
    EXPECT_EQ(read_text(dir / "e.csv"),
              "t,q1,q2,qd1,qd2,qdd1,qdd2,qd1_var,qd2_var,qdd1_var,qdd2_var\n"
              "0,1,-2,0,0,0,0,1,2,3,4\n"
              "0.1,0.3333333333333333,1e-300,10,-0.25,0,12345.678,0.5,0.125,2e-12,7\n");
}

TEST(EstimatesCsv, TheSameEstimatesGiveTheSameBytesAndLargeFilesAreComplete) {
    KinematicSeries s = two_joints(true);
    // Enough rows to cross the writer's 1 MiB chunks several times.
    for (int k = 2; k < 60000; ++k) {
        s.time_s.push_back(k * 0.1);
        for (JointMatrix* m : {&s.position_rad, &s.velocity_rad_s, &s.acceleration_rad_s2,
                               &s.position_variance, &s.velocity_variance,
                               &s.acceleration_variance}) {
            m->data.push_back(k / 7.0);
            m->data.push_back(-k / 3.0);
        }
    }
    ScratchDir dir;
    write_estimates_csv(dir / "a.csv", s);
    write_estimates_csv(dir / "b.csv", s);
    const std::string a = read_text(dir / "a.csv");
    EXPECT_EQ(a, read_text(dir / "b.csv"));
    EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 60001);
    const std::string last_line = a.substr(a.rfind('\n', a.size() - 2) + 1);
    EXPECT_EQ(last_line.rfind(number_text(s.time_s.back()) + ",", 0), 0u) << last_line;
}

// A run folder's kept estimates: the same bytes as the estimates CSV, then an end record that
// counts the samples and that a cut file no longer matches.
TEST(EstimatesCsv, KeptEstimatesAreTheSameRowsFollowedByTheirEndRecord) {
    ScratchDir dir;
    const KinematicSeries s = two_joints(true);
    write_estimates_csv(dir / "plain.csv", s);
    write_kept_estimates_csv(dir / "kept.csv", s);
    const std::string plain = read_text(dir / "plain.csv");
    const std::string kept = read_text(dir / "kept.csv");
    ASSERT_EQ(kept.compare(0, plain.size(), plain), 0);
    EXPECT_EQ(kept.substr(plain.size()), end_record(plain, s.sample_count()));
    const EndRecordCheck check = check_end_record(kept);
    EXPECT_TRUE(check.ok()) << check.problem;
    EXPECT_EQ(check.rows, s.sample_count());
    EXPECT_FALSE(check_end_record(kept.substr(0, kept.size() / 2)).ok());
}

TEST(EstimatesCsv, RefusesMatricesThatDoNotMatchTheTimes) {
    KinematicSeries s = two_joints(false);
    s.velocity_rad_s.data.pop_back();
    ScratchDir dir;
    EXPECT_THROW(write_estimates_csv(dir / "e.csv", s), std::invalid_argument);
    EXPECT_FALSE(std::filesystem::exists(dir / "e.csv"));
}

}  // namespace
}  // namespace estbench
