#include "matrix/shard.hpp"

#include <charconv>

namespace estbench {

namespace {
bool parse_count(const std::string& text, std::size_t& value) {
    if (text.empty()) return false;
    auto [ptr, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && ptr == text.data() + text.size();
}
}  // namespace

Shard parse_shard(const std::string& text) {
    const auto slash = text.find('/');
    Shard shard;
    if (slash == std::string::npos || !parse_count(text.substr(0, slash), shard.index) ||
        !parse_count(text.substr(slash + 1), shard.count) || shard.count == 0 ||
        shard.index == 0 || shard.index > shard.count)
        throw ShardError("--shard '" + text + "': expected I/N with 1 <= I <= N, e.g. 2/8");
    return shard;
}

}  // namespace estbench
