# Scoring metrics on hand-made inputs with known answers, and the CPU-cost summary.
estbench_add_test(scoring_tests
  SOURCES
    test_score_precision.cpp
    test_score_delay.cpp
    test_score_consistency.cpp
    test_score_prepared_truth.cpp
    test_cpu_cost.cpp
    test_warmup_start.cpp
    test_rest_periods.cpp
    test_shifted_error.cpp
  LIBRARIES estbench_scoring estbench_sensor)
