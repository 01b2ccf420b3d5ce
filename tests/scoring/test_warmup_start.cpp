// scoring_start_s: the matrix's absolute warm-up and a plugin's warm-up in seconds from the
// log's first sample both apply; the later one wins.
#include "scoring/warmup_start.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

TEST(ScoringStart, APluginWithoutWarmupSecondsKeepsTheMatrixWarmup) {
    EXPECT_EQ(scoring_start_s(0.5, 0.0, 0.0), 0.5);
    EXPECT_EQ(scoring_start_s(0.5, 3.0, 0.0), 0.5);
}

TEST(ScoringStart, ThePluginsWarmupCountsFromTheFirstSample) {
    EXPECT_EQ(scoring_start_s(0.5, 0.25, 1.0), 1.25);  // plugin's is later
    EXPECT_EQ(scoring_start_s(0.5, 0.0, 0.25), 0.5);   // matrix's is later
    EXPECT_EQ(scoring_start_s(0.0, 2.0, 0.5), 2.5);
}

}  // namespace
}  // namespace estbench
