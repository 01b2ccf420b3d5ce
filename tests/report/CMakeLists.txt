# The reporting layer's writers: exact, deterministic numbers; atomic files.
foreach(unit estimates_csv atomic_file number_text)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_report estbench_results)
endforeach()
# The matrix run's tables (runs.csv, leaderboard.csv, plan.csv, provenance.json, kept estimates).
foreach(unit runs_csv leaderboard_csv provenance_json kept_estimates)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_report estbench_results)
endforeach()
