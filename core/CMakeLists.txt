# The estbench core: one folder per module, each a library with one job.
# A module that the `estbench` binary needs appends its library to the global property
# ESTBENCH_CLI_LIBRARIES; cli/ is added last and links them all.

# The plugin SDK: header-only, the only part a plugin author compiles against.
add_library(estbench_sdk INTERFACE)
add_library(estbench::sdk ALIAS estbench_sdk)
target_include_directories(estbench_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(estbench_sdk INTERFACE cxx_std_20)
set_target_properties(estbench_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS estbench_sdk EXPORT estbenchTargets)
install(DIRECTORY include/estbench DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Private modules include each other as "module/file.hpp" from this folder.
set(ESTBENCH_CORE_DIR ${CMAKE_CURRENT_SOURCE_DIR})

file(GLOB module_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS module_dirs)
  get_filename_component(module ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt AND NOT module STREQUAL "cli")
    add_subdirectory(${dir})
  endif()
endforeach()
add_subdirectory(cli)
