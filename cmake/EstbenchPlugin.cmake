# estbench_add_plugin(<name> SOURCES <file>... [OUTPUT_DIRECTORY <dir>])
#
# Builds one estimator plugin as a MODULE library named <name>.so (no "lib" prefix), linked to
# the header-only SDK, with hidden symbols (only the entry point is exported) and, on GCC,
# -fno-gnu-unique so that the library really unloads and a replaced file is reloaded.
# Works inside the estbench tree and out of tree after find_package(estbench).
function(estbench_add_plugin name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "estbench_add_plugin(${name}): SOURCES is required")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  if(TARGET estbench::sdk)
    target_link_libraries(${name} PRIVATE estbench::sdk)
  else()
    target_link_libraries(${name} PRIVATE estbench_sdk)
  endif()
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${name} PRIVATE -fno-gnu-unique)
  endif()
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  elseif(DEFINED ESTBENCH_PLUGIN_OUTPUT_DIR)
    set_target_properties(${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ESTBENCH_PLUGIN_OUTPUT_DIR})
  endif()
endfunction()
