// --shard I/N: a deterministic slice of a matrix, so that N machines share one matrix.
// Shard I (1-based) takes the cells whose index c (in expand_cells order) has c % N == I - 1,
// with every run of those cells. Seeds vary fastest among cells, so each shard gets a similar
// mix of scenarios, rates and sensors, and a cell's measured log is made once, in one shard.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace estbench {

struct Shard {
    std::size_t index = 1;  // I, 1-based
    std::size_t count = 1;  // N

    bool contains_cell(std::size_t cell_index) const { return cell_index % count == index - 1; }
    bool is_whole() const { return count == 1; }
    std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

class ShardError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// Parses "I/N" with 1 <= I <= N. Throws ShardError saying what was expected.
Shard parse_shard(const std::string& text);

}  // namespace estbench
