estbench_add_test(test_statistics SOURCES test_statistics.cpp LIBRARIES estbench_results)
estbench_add_test(test_leaderboard SOURCES test_leaderboard.cpp LIBRARIES estbench_results)
estbench_add_test(test_run_folder_reader SOURCES test_run_folder_reader.cpp
                  LIBRARIES estbench_results estbench_report)
estbench_add_test(test_end_record SOURCES test_end_record.cpp LIBRARIES estbench_results estbench_hashing)
