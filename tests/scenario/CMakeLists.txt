# Scenario files, the scenario -> truth pipeline, the simulate and measure commands, and the
# report writers for their outputs. Tests that run the CLI depend on the estbench target.
foreach(unit scenario_node truth_rate)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_scenario)
endforeach()
foreach(unit scenario_errors shipped_scenarios scenario_hash simulate_scenario cartesian_path realism_guards)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_scenario)
endforeach()
foreach(unit position_log_csv truth_csv realism_table)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp LIBRARIES estbench_report)
endforeach()
foreach(unit simulate_cli measure_cli)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp)
  add_dependencies(test_${unit} estbench finite_difference)  # measure -> apply uses a plugin
endforeach()
