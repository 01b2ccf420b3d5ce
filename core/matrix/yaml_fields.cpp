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

}  // namespace estbench
