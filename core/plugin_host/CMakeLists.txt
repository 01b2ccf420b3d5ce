# Finds, validates and loads estimator plugins with Boost.DLL; runs estimator instances. Every
# library is first scanned in a child process (plugin_scanner), hence runner/child_process.cpp.
add_library(estbench_plugin_host STATIC
  ${ESTBENCH_CORE_DIR}/runner/child_process.cpp
  plugin_library.cpp
  plugin_scanner.cpp
  scan_cache.cpp
  plugin_catalog.cpp
  estimator_instance.cpp
  parameter_values.cpp)
target_include_directories(estbench_plugin_host PUBLIC ${ESTBENCH_CORE_DIR})
target_link_libraries(estbench_plugin_host
  PUBLIC estbench_sdk
  PRIVATE estbench_hashing Boost::headers Boost::filesystem ${CMAKE_DL_LIBS})
# Relative to the install prefix (absolute if the user made CMAKE_INSTALL_LIBDIR absolute).
target_compile_definitions(estbench_plugin_host PRIVATE
  ESTBENCH_INSTALL_PLUGIN_DIR="${ESTBENCH_INSTALL_PLUGIN_DIR}")
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_plugin_host)
