estbench_add_plugin(foaw_bestfit SOURCES foaw_bestfit.cpp)
# Shared FOAW code lives in plugins/foaw_common/ (header-only).
target_include_directories(foaw_bestfit PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
# -Wno-psabi: foaw_common/band_lanes.hpp's 32-byte vectors never cross a call (always_inline).
target_compile_options(foaw_bestfit PRIVATE -ffp-contract=off $<$<CXX_COMPILER_ID:GNU>:-Wno-psabi>)
install(TARGETS foaw_bestfit LIBRARY DESTINATION ${ESTBENCH_INSTALL_PLUGIN_DIR})
