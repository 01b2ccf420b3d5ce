# `estbench tune`: search spaces, the NLopt searches, training evaluations, tuning jobs in
# isolated worker processes, held-out scoring and the tuned leaderboard (docs/tuning.md).
find_package(NLopt CONFIG REQUIRED)
add_library(estbench_tuning STATIC
  tuning_spec.cpp
  search_space.cpp
  bound_widening.cpp
  declared_range.cpp
  optimizer.cpp
  estimator_setup.cpp
  training_evaluation.cpp
  tuning_records.cpp
  tuning_job.cpp
  tuned_leaderboard.cpp
  tuning_runner.cpp)
target_include_directories(estbench_tuning PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_tuning
  PUBLIC estbench_runner estbench_matrix estbench_results estbench_report estbench_plugin_host
         estbench_scenario estbench_estimation estbench_scoring estbench_sensor
  PRIVATE NLopt::nlopt spdlog::spdlog)
target_compile_options(estbench_tuning PRIVATE -Wall -Wextra)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_tuning)
