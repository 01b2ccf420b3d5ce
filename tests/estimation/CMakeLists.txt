# run_estimator over real plugins: exact finite-difference answers, gaps, failures as data.
estbench_add_test(test_run_estimator SOURCES test_run_estimator.cpp LIBRARIES estbench_estimation)
add_dependencies(test_run_estimator estbench_test_plugins finite_difference)
