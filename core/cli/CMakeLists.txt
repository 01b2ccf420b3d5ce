# The `estbench` command line: one file per subcommand.
add_executable(estbench
  main.cpp
  plugins_command.cpp)
target_link_libraries(estbench PRIVATE estbench_plugin_host CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(estbench PRIVATE ESTBENCH_VERSION="${PROJECT_VERSION}")
set_target_properties(estbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS estbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
