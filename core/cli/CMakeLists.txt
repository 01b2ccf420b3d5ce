# The `estbench` command line: main.cpp plus one *_command.cpp file per subcommand.
file(GLOB command_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_command.cpp)
add_executable(estbench main.cpp ${command_sources})
get_property(module_libraries GLOBAL PROPERTY ESTBENCH_CLI_LIBRARIES)
target_link_libraries(estbench PRIVATE ${module_libraries} CLI11::CLI11 spdlog::spdlog)
target_compile_definitions(estbench PRIVATE ESTBENCH_VERSION="${PROJECT_VERSION}")
target_include_directories(estbench PRIVATE ${ESTBENCH_CORE_DIR})
set_target_properties(estbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
install(TARGETS estbench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Bind every symbol at start-up (-z now) rather than at first call: each matrix run is a forked
# process, and with lazy binding each one looked up again every library function its parent
# had not called yet (the dynamic linker's do_lookup_x was ~3 % of a 50 Hz matrix's CPU time).
target_link_options(estbench PRIVATE -Wl,-z,now)
