# Tests of scripts/plot_results.py, the figures and report of a run folder. Python unittest
# files run by Debian's python3 (with python3-matplotlib and python3-numpy, which
# scripts/install_deps.sh installs); each file is one ctest test.
set(ESTBENCH_PLOT_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter with matplotlib and numpy, for the figure tests")

foreach(unit configurations tables plot_results plot_options plot_failures)
  add_test(NAME plot.${unit}
           COMMAND ${ESTBENCH_PLOT_PYTHON} -m unittest -v test_${unit}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(plot.${unit} PROPERTIES
    TIMEOUT 300
    ENVIRONMENT "MPLBACKEND=Agg;PYTHONDONTWRITEBYTECODE=1")
endforeach()
