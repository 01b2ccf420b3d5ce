# End-to-end tests of the `estbench` binary (ESTBENCH_CLI), one file per subcommand.
estbench_add_test(test_apply_command SOURCES test_apply_command.cpp)
add_dependencies(test_apply_command estbench estbench_test_plugins finite_difference
  savitzky_golay_centred)
estbench_add_test(test_plugins_command SOURCES test_plugins_command.cpp)
add_dependencies(test_plugins_command estbench estbench_test_plugins finite_difference
  savitzky_golay_centred)
estbench_add_test(test_hostile_plugins SOURCES test_hostile_plugins.cpp LIBRARIES estbench_input)
add_dependencies(test_hostile_plugins estbench estbench_test_plugins finite_difference kalman)
