# Smoke runs of the libFuzzer targets (fuzz/, a clang project of its own): one test builds it
# with clang into ${CMAKE_BINARY_DIR}/fuzz through scripts/fuzz.sh, then each target runs for
# 5 s on its seed corpus; a crash, sanitizer report, leak or hang fails the test. The long runs
# (10^6 executions per target) are scripts/fuzz.sh's job, figures in docs/fuzzing.md.
# Without clang and libFuzzer (scripts/install_deps.sh installs clang-14 and libfuzzer-14-dev)
# each test is skipped with a message saying so.
set(fuzz_targets fuzz_plain_csv fuzz_rostopic_csv fuzz_matrix_yaml fuzz_sensor_yaml
                 fuzz_scenario_yaml fuzz_urdf)
set(fuzz_script ${PROJECT_SOURCE_DIR}/scripts/fuzz.sh)
set(fuzz_env "ESTBENCH_FUZZ_BUILD=${CMAKE_BINARY_DIR}/fuzz" "ESTBENCH_FUZZ_WORK=${CMAKE_BINARY_DIR}/fuzz/smoke")
find_program(FUZZ_CLANGXX NAMES clang++-14 clang++)
find_file(FUZZ_LIBFUZZER libclang_rt.fuzzer-x86_64.a
          PATHS /usr/lib/llvm-14/lib/clang PATH_SUFFIXES 14/lib/linux 14.0.6/lib/linux
          NO_DEFAULT_PATH)
if(NOT FUZZ_LIBFUZZER)
  file(GLOB FUZZ_LIBFUZZER /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a)
endif()

if(FUZZ_CLANGXX AND FUZZ_LIBFUZZER)
  add_test(NAME fuzz.build COMMAND ${fuzz_script} --build-only)
  set_tests_properties(fuzz.build PROPERTIES TIMEOUT 1500 ENVIRONMENT "${fuzz_env}"
                       FIXTURES_SETUP fuzz_targets_built)
  foreach(target IN LISTS fuzz_targets)
    add_test(NAME fuzz.smoke.${target} COMMAND ${fuzz_script} --no-build -n 100000000 -t 5 ${target})
    set_tests_properties(fuzz.smoke.${target} PROPERTIES TIMEOUT 120 ENVIRONMENT "${fuzz_env}"
                         FIXTURES_REQUIRED fuzz_targets_built)
  endforeach()
else()
  foreach(target IN LISTS fuzz_targets)
    add_test(NAME fuzz.smoke.${target}
             COMMAND sh -c "echo 'skipped: clang++-14 or libFuzzer (libfuzzer-14-dev) not found; scripts/install_deps.sh installs both'; exit 77")
    set_tests_properties(fuzz.smoke.${target} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
