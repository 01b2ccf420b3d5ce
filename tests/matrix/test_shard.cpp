// --shard I/N: parsing, and that the N shards partition the cells.
#include "matrix/shard.hpp"

#include <gtest/gtest.h>

namespace estbench {
namespace {

TEST(Shard, Parses) {
    const Shard s = parse_shard("2/8");
    EXPECT_EQ(s.index, 2u);
    EXPECT_EQ(s.count, 8u);
    EXPECT_EQ(s.text(), "2/8");
    EXPECT_TRUE(parse_shard("1/1").is_whole());
}

TEST(Shard, RejectsMalformedText) {
    for (const char* bad : {"", "3", "0/2", "3/2", "1/0", "a/b", "1/2/3", "-1/2", "1 /2"})
        EXPECT_THROW(parse_shard(bad), ShardError) << bad;
    try {
        parse_shard("3/2");
    } catch (const ShardError& e) {
        EXPECT_NE(std::string(e.what()).find("expected I/N with 1 <= I <= N"), std::string::npos);
    }
}

TEST(Shard, ShardsPartitionTheCellsRoundRobin) {
    const std::size_t n = 3;
    for (std::size_t cell = 0; cell < 20; ++cell) {
        int owners = 0;
        for (std::size_t i = 1; i <= n; ++i) owners += Shard{i, n}.contains_cell(cell) ? 1 : 0;
        EXPECT_EQ(owners, 1) << cell;
        EXPECT_TRUE((Shard{cell % n + 1, n}.contains_cell(cell)));
    }
}

}  // namespace
}  // namespace estbench
