# Estimator plugins, each loaded from the build's plugin folder through the host, on analytic
# and hand-made signals; plus the FOAW window logic on its own (the header-only foaw_common).
set(estimator_plugin_targets finite_difference kalman foaw_endfit foaw_bestfit
  savitzky_golay_centred)

foreach(name finite_difference kalman foaw_endfit foaw_bestfit savitzky_golay_centred)
  estbench_add_test(test_estimator_${name} SOURCES test_${name}.cpp LIBRARIES estbench_plugin_host)
  add_dependencies(test_estimator_${name} ${estimator_plugin_targets})
endforeach()
target_link_libraries(test_estimator_kalman PRIVATE Eigen3::Eigen)
target_link_libraries(test_estimator_savitzky_golay_centred PRIVATE Eigen3::Eigen)

estbench_add_test(test_estimator_foaw_window SOURCES test_foaw_window.cpp
  LIBRARIES estbench_plugin_host)
add_dependencies(test_estimator_foaw_window ${estimator_plugin_targets})
target_include_directories(test_estimator_foaw_window PRIVATE ${PROJECT_SOURCE_DIR}/plugins)

# The FOAW tests compare the plain and incremental end-fit bit for bit: same arithmetic rules
# as the plugins (no fused multiply-adds).
foreach(name foaw_endfit foaw_bestfit foaw_window)
  target_compile_options(test_estimator_${name} PRIVATE -ffp-contract=off)
endforeach()
