# The ground-truth simulation: the only module that includes Simbody.
# Simbody 3.7's headers need C++17 (not C++20) with GCC 12, and -UNDEBUG: Debian built SimTKcommon
# without NDEBUG and StateImpl.h changes class layout under NDEBUG (see debian-deps.md).
# Vec.h trips GCC 12's -Warray-bounds: header noise, silenced for this target only.
add_library(estbench_sim STATIC
  arm_model.cpp
  arm_forces.cpp
  plant.cpp
  truth_recorder.cpp
  chain_dynamics.cpp
  dense_reports.cpp
  simulate.cpp
  kinematics.cpp)
target_include_directories(estbench_sim PUBLIC ${ESTBENCH_CORE_DIR})
set_target_properties(estbench_sim PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON)
target_compile_options(estbench_sim PRIVATE -UNDEBUG -Wall -Wextra -Wno-array-bounds)
target_link_libraries(estbench_sim
  PUBLIC estbench_robot estbench_series
  PRIVATE SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen)
set_property(GLOBAL APPEND PROPERTY ESTBENCH_CLI_LIBRARIES estbench_sim)
