#include "matrix/yaml_fields.hpp"

namespace estbench {

void raise_matrix_error(const std::string& message) { throw MatrixError(message); }

namespace {
int line_of(const YAML::Node& node) {
    if (!node.IsDefined()) return 0;
    const YAML::Mark mark = node.Mark();
    return mark.line < 0 ? 0 : mark.line + 1;
}
}  // namespace

YamlPlace::YamlPlace(std::filesystem::path file, YAML::Node node, std::string key)
    : StrictNode(std::move(file), node, std::move(key), line_of(node), raise_matrix_error) {}

std::vector<std::uint64_t> read_seed_list(const YamlPlace& place) {
    std::vector<std::uint64_t> seeds;
    if (place.node().IsMap()) {
        place.require_mapping({"count", "first"});
        const std::uint64_t count = place.required("count").as_unsigned();
        const YamlPlace first_place = place.child("first");
        const std::uint64_t first = first_place.present() ? first_place.as_unsigned() : 1;
        if (count == 0) place.child("count").fail("expected at least one seed");
        if (count > 100000) place.child("count").fail("expected at most 100000 seeds");
        for (std::uint64_t k = 0; k < count; ++k) seeds.push_back(first + k);
        return seeds;
    }
    if (!place.node().IsSequence() || place.node().size() == 0)
        place.fail("expected a list of seeds or a mapping {count: N, first: S}");
    for (std::size_t i = 0; i < place.node().size(); ++i) {
        const YamlPlace item = place.element(i);
        const std::uint64_t seed = item.as_unsigned();
        if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
            item.fail("seed listed twice");
        seeds.push_back(seed);
    }
    return seeds;
}

}  // namespace estbench
