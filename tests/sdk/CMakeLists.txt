# The SDK as a stranger uses it: install estbench into a temporary prefix, build the example
# plugin of examples/out_of_tree_plugin against it with find_package(estbench), drop the .so
# into a folder, and check that the installed estbench lists it and runs it.
# Needs a complete build (cmake --install copies every installed target).
add_test(NAME sdk_out_of_tree_plugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin_test.sh
                 ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/out_of_tree_plugin)
set_tests_properties(sdk_out_of_tree_plugin PROPERTIES TIMEOUT 180)

# ABI 1.0 backward compatibility (issue 8): real plugins compiled against a frozen copy of the
# 1.0 SDK headers (tests/sdk/abi_1_0: never edit them), into their own folder, loaded by this
# 1.1 host and compared bit for bit with the same sources built against the current headers.
# The sources must stay 1.0-only (no 1.1 field) for this to build; that is the point.
set(ESTBENCH_ABI_1_0_PLUGIN_DIR ${CMAKE_BINARY_DIR}/abi_1_0_plugins)
function(estbench_add_abi_1_0_plugin name source)
  add_library(abi_1_0_${name} MODULE ${source})
  # Only the frozen headers: not estbench_sdk, whose include folder holds the 1.1 ones.
  target_include_directories(abi_1_0_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/abi_1_0)
  target_compile_features(abi_1_0_${name} PRIVATE cxx_std_20)
  set_target_properties(abi_1_0_${name} PROPERTIES
    PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${ESTBENCH_ABI_1_0_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(abi_1_0_${name} PRIVATE -fno-gnu-unique)
  endif()
endfunction()
estbench_add_abi_1_0_plugin(finite_difference
  ${PROJECT_SOURCE_DIR}/plugins/finite_difference/finite_difference.cpp)
estbench_add_abi_1_0_plugin(setup_echo ${PROJECT_SOURCE_DIR}/tests/test_plugins/setup_echo.cpp)

estbench_add_test(test_abi_1_0_plugins SOURCES test_abi_1_0_plugins.cpp
  LIBRARIES estbench_estimation)
target_compile_definitions(test_abi_1_0_plugins PRIVATE
  ESTBENCH_ABI_1_0_PLUGIN_DIR="${ESTBENCH_ABI_1_0_PLUGIN_DIR}")
add_dependencies(test_abi_1_0_plugins abi_1_0_finite_difference abi_1_0_setup_echo
  finite_difference estbench_test_plugins)
