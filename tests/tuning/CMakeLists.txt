# The tuning protocol: NLopt searches on planted optima, search spaces, the tuning section,
# the training objective against the scorer, the worker's report lines, the tuned tables'
# headers, and `estbench tune` end to end on the small fixture matrices (tests/fixtures/tuning/).
estbench_add_test(tuning_tests
  SOURCES
    test_optimizer.cpp
    test_search_space.cpp
    test_bound_widening.cpp
    test_tuning_job.cpp
    test_tuning_spec.cpp
    test_training_evaluation.cpp
    test_tuning_records.cpp
    test_tuned_leaderboard_csv.cpp
  LIBRARIES estbench_tuning)
estbench_add_test(test_tune_command SOURCES test_tune_command.cpp LIBRARIES estbench_input)
add_dependencies(test_tune_command estbench estbench_test_plugins finite_difference kalman foaw_endfit)
