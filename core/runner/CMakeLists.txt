# `estbench run`: plans a matrix, runs it in isolated worker processes (truth cached, results
# written as they complete, resumable), and aggregates the run folder's tables.
execute_process(COMMAND git -C ${PROJECT_SOURCE_DIR} rev-parse HEAD
                OUTPUT_VARIABLE estbench_configured_commit OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE git_result)
if(NOT git_result EQUAL 0 OR estbench_configured_commit STREQUAL "")
  set(estbench_configured_commit "unknown")
endif()

# child_process.cpp is built into estbench_plugin_host (its plugin scanner forks too).
add_library(estbench_runner STATIC
  truth_cache.cpp
  matrix_plan.cpp
  run_execution.cpp
  sensor_description.cpp
  cell_worker.cpp
  progress.cpp
  host_facts.cpp
  aggregation.cpp
  matrix_runner.cpp
  shard_merge.cpp
  huge_pages.cpp
  folder_lock.cpp)
target_include_directories(estbench_runner PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_runner
  PUBLIC estbench_matrix estbench_results estbench_report estbench_plugin_host
         estbench_scenario estbench_estimation estbench_scoring estbench_sensor
  PRIVATE estbench_hashing spdlog::spdlog)
target_compile_options(estbench_runner PRIVATE -Wall -Wextra)
set_source_files_properties(host_facts.cpp PROPERTIES COMPILE_DEFINITIONS
  "ESTBENCH_VERSION=\"${PROJECT_VERSION}\";ESTBENCH_SOURCE_TREE=\"${PROJECT_SOURCE_DIR}\";ESTBENCH_CONFIGURED_COMMIT=\"${estbench_configured_commit}\";ESTBENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_runner)
