# The scenario matrix file: reading it, expanding it into cells and runs, shards, run ids.
add_library(estbench_matrix STATIC
  yaml_fields.cpp
  matrix_file.cpp
  expansion.cpp
  shard.cpp
  run_identity.cpp)
target_include_directories(estbench_matrix PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_matrix PUBLIC estbench_series estbench_sensor estbench_yaml yaml-cpp
                                      PRIVATE estbench_hashing)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_matrix)
