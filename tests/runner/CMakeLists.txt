# The runner: worker processes, the truth cache, and `estbench run` / `estbench leaderboard`
# end to end on the tiny fixture matrices (tests/fixtures/matrix/).
estbench_add_test(test_child_process SOURCES test_child_process.cpp LIBRARIES estbench_runner)
estbench_add_test(test_truth_cache SOURCES test_truth_cache.cpp LIBRARIES estbench_runner)
estbench_add_test(test_sensor_description SOURCES test_sensor_description.cpp
  LIBRARIES estbench_runner)
estbench_add_test(test_temporary_files SOURCES test_temporary_files.cpp LIBRARIES estbench_runner)
estbench_add_test(test_run_settings SOURCES test_run_settings.cpp LIBRARIES estbench_runner)
foreach(unit misbehaving_plugins determinism resume shard_merge run_folder_rules host_failures
        result_integrity matrix_changes)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_results estbench_input
                    estbench_report)
  add_dependencies(test_${unit} estbench estbench_test_plugins finite_difference kalman foaw_endfit)
endforeach()
