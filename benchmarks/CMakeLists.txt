# Google Benchmark targets, one folder each (benchmarks/<name>/CMakeLists.txt).
# Run them with scripts/benchmark.sh; figures and machine go in the README.
file(GLOB benchmark_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS benchmark_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
