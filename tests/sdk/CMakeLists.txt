# The SDK as a stranger uses it: install estbench into a temporary prefix, build the example
# plugin of examples/out_of_tree_plugin against it with find_package(estbench), drop the .so
# into a folder, and check that the installed estbench lists it and runs it.
# Needs a complete build (cmake --install copies every installed target).
add_test(NAME sdk_out_of_tree_plugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin_test.sh
                 ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/out_of_tree_plugin)
set_tests_properties(sdk_out_of_tree_plugin PROPERTIES TIMEOUT 180)
