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
  folder_lock.cpp
  run_settings.cpp
  temporary_files.cpp)
target_include_directories(estbench_runner PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_runner
  PUBLIC estbench_matrix estbench_results estbench_report estbench_plugin_host
         estbench_scenario estbench_estimation estbench_scoring estbench_sensor
  PRIVATE estbench_hashing spdlog::spdlog)
target_compile_options(estbench_runner PRIVATE -Wall -Wextra)
set_source_files_properties(host_facts.cpp PROPERTIES COMPILE_DEFINITIONS
  "ESTBENCH_VERSION=\"${PROJECT_VERSION}\";ESTBENCH_SOURCE_TREE=\"${PROJECT_SOURCE_DIR}\";ESTBENCH_CONFIGURED_COMMIT=\"${estbench_configured_commit}\";ESTBENCH_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\"")
# The truth cache's key holds a digest of the code that makes a truth (simulation, robot model,
# trajectories, scenarios), so that a cached truth cannot outlive a change of the simulator.
# CMake configures again whenever one of these files changes, which renews the digest.
file(GLOB_RECURSE estbench_truth_code RELATIVE ${ESTBENCH_CORE_DIR} CONFIGURE_DEPENDS
     ${ESTBENCH_CORE_DIR}/sim/* ${ESTBENCH_CORE_DIR}/robot/* ${ESTBENCH_CORE_DIR}/trajectory/*
     ${ESTBENCH_CORE_DIR}/scenario/*)
list(SORT estbench_truth_code)
set(estbench_truth_code_digests "")
foreach(code_file IN LISTS estbench_truth_code)
  file(SHA256 ${ESTBENCH_CORE_DIR}/${code_file} code_digest)
  string(APPEND estbench_truth_code_digests "${code_file} ${code_digest}\n")
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ESTBENCH_CORE_DIR}/${code_file})
endforeach()
string(SHA256 estbench_truth_code_sha256 "${estbench_truth_code_digests}")
set_source_files_properties(truth_cache.cpp PROPERTIES COMPILE_DEFINITIONS
  "ESTBENCH_TRUTH_CODE_SHA256=\"${estbench_truth_code_sha256}\"")
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_runner)
