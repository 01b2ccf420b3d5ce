// The truth cache file: exact round trip, keys, and files that do not read back are absent.
#include "runner/truth_cache.hpp"
#include "support/scratch_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace estbench {
namespace {

KinematicSeries small_truth() {
    KinematicSeries truth;
    truth.joint_names = {"q1", "joint two"};
    for (JointMatrix* m : {&truth.position_rad, &truth.velocity_rad_s, &truth.acceleration_rad_s2,
                           &truth.position_variance, &truth.velocity_variance,
                           &truth.acceleration_variance})
        m->joint_count = 2;
    for (int k = 0; k < 5; ++k) {
        truth.time_s.push_back(k * 1e-4);
        const double q[2] = {0.1 * k + 1.0 / 3.0, -k * 1e-17};
        truth.position_rad.append(q);
        truth.velocity_rad_s.append(q);
        truth.acceleration_rad_s2.append(q);
    }
    return truth;
}

TEST(TruthCache, RoundTripsBitForBit) {
    testing::ScratchDir dir;
    const KinematicSeries truth = small_truth();
    const auto file = dir / "truth.bin";
    save_truth(file, truth);
    const auto back = load_truth(file);
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->joint_names, truth.joint_names);
    EXPECT_EQ(back->time_s, truth.time_s);
    EXPECT_EQ(back->position_rad.data, truth.position_rad.data);
    EXPECT_EQ(back->velocity_rad_s.data, truth.velocity_rad_s.data);
    EXPECT_EQ(back->acceleration_rad_s2.data, truth.acceleration_rad_s2.data);
    EXPECT_EQ(back->joint_count(), 2u);
    EXPECT_FALSE(back->has_variances());
}

TEST(TruthCache, TruncatedOrForeignFilesAreAbsent) {
    testing::ScratchDir dir;
    const auto file = dir / "truth.bin";
    EXPECT_FALSE(load_truth(file).has_value());
    save_truth(file, small_truth());
    const std::string bytes = testing::read_text(file);
    std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() - 9);
    EXPECT_FALSE(load_truth(file).has_value());
    std::ofstream(file, std::ios::binary | std::ios::trunc) << "t,q1\n0,1\n";
    EXPECT_FALSE(load_truth(file).has_value());
}

TEST(TruthCache, KeyDependsOnContentHashAndRate) {
    const auto a = truth_cache_file("c", std::string(64, 'a'), 10000);
    EXPECT_EQ(a.parent_path(), "c");
    EXPECT_EQ(a.filename().string().size(), std::string("truth-0123456789abcdef.bin").size());
    EXPECT_EQ(a, truth_cache_file("c", std::string(64, 'a'), 10000));
    EXPECT_NE(a, truth_cache_file("c", std::string(64, 'b'), 10000));
    EXPECT_NE(a, truth_cache_file("c", std::string(64, 'a'), 1000));
}

}  // namespace
}  // namespace estbench
