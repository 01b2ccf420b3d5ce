# Estimator plugins, each loaded from the build's plugin folder through the host, on analytic
# and hand-made signals; plus the FOAW window logic on its own (the header-only foaw_common).
set(estimator_plugin_targets finite_difference kalman kalman_cv kalman_cj kalman_adaptive
  foaw_endfit foaw_bestfit savitzky_golay_centred)

foreach(name finite_difference kalman kalman_cv kalman_cj kalman_adaptive foaw_endfit
    foaw_bestfit savitzky_golay_centred)
  estbench_add_test(test_estimator_${name} SOURCES test_${name}.cpp LIBRARIES estbench_plugin_host)
  add_dependencies(test_estimator_${name} ${estimator_plugin_targets})
endforeach()
foreach(name kalman kalman_cv kalman_cj kalman_adaptive savitzky_golay_centred)
  target_link_libraries(test_estimator_${name} PRIVATE Eigen3::Eigen)
endforeach()

# The 3-state kalman exactly as estbench 1.0 shipped it, in its own folder (not a shipped
# plugin): test_kalman shows the refactored family member reproduces it bit for bit.
set(ESTBENCH_FROZEN_PLUGIN_DIR ${CMAKE_BINARY_DIR}/frozen_plugins)
estbench_add_plugin(kalman_1_0 SOURCES kalman_1_0/kalman_1_0.cpp
  OUTPUT_DIRECTORY ${ESTBENCH_FROZEN_PLUGIN_DIR})
target_link_libraries(kalman_1_0 PRIVATE Eigen3::Eigen)
add_dependencies(test_estimator_kalman kalman_1_0)
target_compile_definitions(test_estimator_kalman PRIVATE
  ESTBENCH_FROZEN_PLUGIN_DIR="${ESTBENCH_FROZEN_PLUGIN_DIR}")

# The family's Riccati solve and model, header-only (plugins/kalman_common), on their own.
estbench_add_test(test_kalman_riccati SOURCES test_kalman_riccati.cpp)
target_include_directories(test_kalman_riccati PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(test_kalman_riccati PRIVATE Eigen3::Eigen)

estbench_add_test(test_estimator_foaw_window SOURCES test_foaw_window.cpp
  LIBRARIES estbench_plugin_host)
add_dependencies(test_estimator_foaw_window ${estimator_plugin_targets})
target_include_directories(test_estimator_foaw_window PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_compile_options(test_estimator_foaw_window PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)

# The FOAW tests compare the plain and incremental end-fit bit for bit: same arithmetic rules
# as the plugins (no fused multiply-adds).
foreach(name foaw_endfit foaw_bestfit foaw_window)
  target_compile_options(test_estimator_${name} PRIVATE -ffp-contract=off)
endforeach()

# The causal estimators beyond the paper (issue 8): savitzky_golay, alpha_beta_gamma,
# butterworth_difference, levant_differentiator.
foreach(name savitzky_golay alpha_beta_gamma butterworth_difference levant_differentiator)
  estbench_add_test(test_estimator_${name} SOURCES test_${name}.cpp LIBRARIES estbench_plugin_host)
  add_dependencies(test_estimator_${name} ${name})
  target_link_libraries(test_estimator_${name} PRIVATE Eigen3::Eigen)
endforeach()
add_dependencies(test_estimator_alpha_beta_gamma kalman)

# The Kalman family's RTS smoother algorithm (header-only) against a dense batch solve.
estbench_add_test(test_estimator_kalman_rts SOURCES test_kalman_rts.cpp
  LIBRARIES estbench_plugin_host)
target_include_directories(test_estimator_kalman_rts PRIVATE ${PROJECT_SOURCE_DIR}/plugins)
target_link_libraries(test_estimator_kalman_rts PRIVATE Eigen3::Eigen)
add_dependencies(test_estimator_kalman_rts ${estimator_plugin_targets} kalman_rts)
