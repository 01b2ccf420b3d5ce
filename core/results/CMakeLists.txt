# Results of a matrix run as data: statuses, runs.csv rows, the plan, reading them back from a
# run folder, and the leaderboard's statistics. Writing files is core/report's job.
find_package(Boost 1.74 REQUIRED)
add_library(estbench_results STATIC
  statistics.cpp
  leaderboard.cpp
  run_folder_reader.cpp
  end_record.cpp)
target_include_directories(estbench_results PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_results PUBLIC estbench_series PRIVATE estbench_input estbench_hashing Boost::headers)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_results)
