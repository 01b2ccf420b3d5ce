# End-to-end tests of the `estbench` binary (ESTBENCH_CLI), one file per subcommand.
estbench_add_test(test_apply_command SOURCES test_apply_command.cpp)
add_dependencies(test_apply_command estbench estbench_test_plugins finite_difference
  savitzky_golay_centred)
estbench_add_test(test_plugins_command SOURCES test_plugins_command.cpp)
add_dependencies(test_plugins_command estbench estbench_test_plugins finite_difference
  savitzky_golay_centred)

# `estbench apply -i BAG` against ROS's own `rostopic echo -p -b` CSV of the same bag.
add_test(NAME cli.apply_rosbag
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_apply_rosbag.sh $<TARGET_FILE:estbench>)
set_tests_properties(cli.apply_rosbag PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

estbench_add_test(test_apply_causal_estimators SOURCES test_apply_causal_estimators.cpp)
add_dependencies(test_apply_causal_estimators estbench savitzky_golay alpha_beta_gamma
  butterworth_difference levant_differentiator kalman_cv kalman_cj kalman_adaptive kalman_rts
  savitzky_golay_centred)

estbench_add_test(test_hostile_plugins SOURCES test_hostile_plugins.cpp LIBRARIES estbench_input)
add_dependencies(test_hostile_plugins estbench estbench_test_plugins finite_difference kalman)
