# Tests of scripts/plot_results.py, the figures and report of a run folder. Python unittest
# files run by Debian's python3 (with python3-matplotlib and python3-numpy, which
# scripts/install_deps.sh installs); each file is one ctest test.
set(ESTBENCH_PLOT_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter with matplotlib and numpy, for the figure tests")
set(plot_test_environment MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1)

foreach(unit configurations tables time_configs plot_results plot_options plot_failures robustness)
  add_test(NAME plot.${unit}
           COMMAND ${ESTBENCH_PLOT_PYTHON} -m unittest -v test_${unit}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(plot.${unit} PROPERTIES TIMEOUT 300
                       ENVIRONMENT "${plot_test_environment}")
endforeach()

# The real runner on its small test matrices, then the plotting script on its folders. Needs
# the estbench binary, the plugins and the misbehaving test plugins built.
add_test(NAME plot.real_run
         COMMAND ${ESTBENCH_PLOT_PYTHON} -m unittest -v test_plot_real_run
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(plot.real_run PROPERTIES TIMEOUT 300
  ENVIRONMENT "${plot_test_environment};ESTBENCH_CLI=$<TARGET_FILE:estbench>;ESTBENCH_TEST_PLUGIN_DIR=${ESTBENCH_TEST_PLUGIN_DIR}")
