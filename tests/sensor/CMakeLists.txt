# The sensor model and the truth interpolation it samples with.
estbench_add_test(sensor_tests
  SOURCES
    test_portable_random.cpp
    test_truth_interpolation.cpp
    test_measure_sampling.cpp
    test_measure_noise.cpp
    test_measure_drops.cpp
    test_measure_determinism.cpp
    test_sensor_yaml.cpp
    test_stamp_model.cpp
    test_sensor_timing.cpp
    test_burst_process.cpp
    test_measure_repeats.cpp
  LIBRARIES estbench_sensor yaml-cpp)
