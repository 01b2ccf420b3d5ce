# A real Slurm run of scripts/slurm_matrix.sh on a one-node cluster that the test starts on the
# loopback (Debian's slurm-wlm and munge); "Skipped" with the reason where they cannot start.
add_test(NAME slurm.matrix
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_slurm_matrix.sh $<TARGET_FILE:estbench>
                 ${PROJECT_SOURCE_DIR}/tests/fixtures/matrix/tiny_matrix.yaml 3)
set_tests_properties(slurm.matrix PROPERTIES TIMEOUT 420 SKIP_RETURN_CODE 77
                     ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
