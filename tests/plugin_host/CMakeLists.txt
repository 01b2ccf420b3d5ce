# The plugin host against real shared libraries: the shipped finite_difference plugin and the
# misbehaving test plugins of tests/test_plugins (and their raw-C hostile/ ones).
foreach(unit plugin_library plugin_catalog estimator_instance parameter_values plugin_scanner
        host_guards)
  estbench_add_test(test_${unit} SOURCES test_${unit}.cpp
                    LIBRARIES estbench_plugin_host ${CMAKE_DL_LIBS})
  add_dependencies(test_${unit} estbench_test_plugins finite_difference kalman)
endforeach()
