// The kept-estimates window and its index.
#include "report/kept_estimates.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <unistd.h>

namespace estbench {
namespace {

KinematicSeries ramp(std::size_t samples, double rate_hz, bool variances) {
    KinematicSeries s;
    s.joint_names = {"q1", "q2"};
    for (JointMatrix* m : {&s.position_rad, &s.velocity_rad_s, &s.acceleration_rad_s2,
                           &s.position_variance, &s.velocity_variance, &s.acceleration_variance})
        m->joint_count = 2;
    for (std::size_t k = 0; k < samples; ++k) {
        const double t = double(k) / rate_hz;
        s.time_s.push_back(t);
        const double row[2] = {t, -t};
        s.position_rad.append(row);
        s.velocity_rad_s.append(row);
        s.acceleration_rad_s2.append(row);
        if (variances) s.velocity_variance.append(row);
    }
    return s;
}

TEST(KeptEstimates, WindowIsInclusiveAndStridesFromTheFirstSample) {
    const KinematicSeries s = ramp(101, 100.0, false);  // t = 0 .. 1 s
    const KinematicSeries w = slice_window(s, {0.25, 0.5});
    ASSERT_EQ(w.sample_count(), 26u);
    EXPECT_DOUBLE_EQ(w.time_s.front(), 0.25);
    EXPECT_DOUBLE_EQ(w.time_s.back(), 0.5);
    EXPECT_DOUBLE_EQ(w.position_rad.at(0, 1), -0.25);
    // Every 10th sample of the series: t = 0.3, 0.4, 0.5 (0.25 is not on the stride).
    const KinematicSeries strided = slice_window(s, {0.25, 0.5}, 10);
    ASSERT_EQ(strided.sample_count(), 3u);
    EXPECT_DOUBLE_EQ(strided.time_s[0], 0.3);
    EXPECT_TRUE(strided.velocity_variance.data.empty());
}

TEST(KeptEstimates, VariancesAreSlicedToo) {
    const KinematicSeries w = slice_window(ramp(11, 10.0, true), {0.0, 0.35});
    EXPECT_EQ(w.sample_count(), 4u);
    EXPECT_EQ(w.velocity_variance.sample_count(), 4u);
    EXPECT_TRUE(w.has_variances());
}

TEST(KeptEstimates, IndexFile) {
    const auto file = std::filesystem::temp_directory_path() /
                      ("estbench-index-" + std::to_string(::getpid()) + ".csv");
    write_estimates_index(file, {{"kalman", "q=0.01;continuous=0", "toy", 50, "paper", 1, "0123.csv"}});
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_EQ(text.str(), "estimator,params,scenario,rate_hz,sensor,seed,file\n"
                          "kalman,q=0.01;continuous=0,toy,50,paper,1,0123.csv\n");
    std::filesystem::remove(file);
}

}  // namespace
}  // namespace estbench
