# The strict YAML module shared by the scenario, sensor, matrix and tuning readers.
estbench_add_test(test_strict_node SOURCES test_strict_node.cpp LIBRARIES estbench_yaml)
