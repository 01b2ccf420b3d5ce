# The memory limit holds: a runaway allocation (hostile plugin `misbehaves`, mode 5) under
# `apply` and under a `run` worker ends with status out_of_memory, its worker's peak resident
# memory within --memory-limit and estbench's whole process tree within the limit plus 256 MiB
# for the parent (scripts/memory_limit_check.py, which also reports MemAvailable; that figure is
# not checked here, other processes move it). Not a timing test.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME limits.runaway_allocation_stops_at_memory_limit
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/memory_limit_check.py
                   --estbench $<TARGET_FILE:estbench>
                   --plugin-dir ${ESTBENCH_HOSTILE_PLUGIN_DIR}/misbehaves --limit-mib 512 --check)
  set_tests_properties(limits.runaway_allocation_stops_at_memory_limit PROPERTIES TIMEOUT 300
                       ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
