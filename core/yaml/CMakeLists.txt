# Strict YAML reading shared by the scenario, sensor, matrix and tuning readers: one node type
# that knows its file, line and key path, and one error format "file:line: key: what".
add_library(estbench_yaml STATIC strict_node.cpp)
target_include_directories(estbench_yaml PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_yaml PUBLIC yaml-cpp)
target_compile_features(estbench_yaml PUBLIC cxx_std_20)
target_compile_options(estbench_yaml PRIVATE -Wall -Wextra -Wpedantic)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_yaml)
