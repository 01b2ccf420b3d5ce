# Tests of scripts/leaderboard_page.py (DIR/index.html): the generator by Debian's python3
# unittest, and the page itself in headless Chromium driven over the DevTools protocol
# (Debian's chromium and python3-websocket; those tests report "Skipped" when either is
# missing, with the reason on their output).
set(ESTBENCH_PAGE_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter for the leaderboard page and its tests (Debian's)")

add_test(NAME page.generator
         COMMAND ${ESTBENCH_PAGE_PYTHON} -m unittest -v test_leaderboard_page
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(page.generator PROPERTIES TIMEOUT 300
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# A fresh page of the published default run (its committed leaderboard, figures and
# provenance), of the plotting fixture's run folder (non-causal rows, failed runs), and the
# committed results/default/index.html itself when there is one.
set(chromium_check ${ESTBENCH_PAGE_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_page_in_chromium.py)
add_test(NAME page.chromium_default_run
         COMMAND ${chromium_check} --from-run ${PROJECT_SOURCE_DIR}/results/default
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/default_run_page.png)
add_test(NAME page.chromium_fixture_run
         COMMAND ${chromium_check} --from-run ${PROJECT_SOURCE_DIR}/tests/fixtures/plot_run
                 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/fixture_run_page.png)
add_test(NAME page.chromium_committed_page
         COMMAND ${chromium_check} --if-present ${PROJECT_SOURCE_DIR}/results/default/index.html)
set_tests_properties(page.chromium_default_run page.chromium_fixture_run
                     page.chromium_committed_page PROPERTIES
                     TIMEOUT 300 SKIP_RETURN_CODE 77 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
