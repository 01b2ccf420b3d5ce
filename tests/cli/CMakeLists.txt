# End-to-end tests of the `estbench` binary (ESTBENCH_CLI), one file per subcommand.
estbench_add_test(test_apply_command SOURCES test_apply_command.cpp)
add_dependencies(test_apply_command estbench estbench_test_plugins finite_difference)
estbench_add_test(test_apply_causal_estimators SOURCES test_apply_causal_estimators.cpp)
add_dependencies(test_apply_causal_estimators estbench savitzky_golay alpha_beta_gamma
  butterworth_difference levant_differentiator)
