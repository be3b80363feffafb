# Google Benchmark programs; their figures go to docs/benchmarks.md with the command that
# reproduces them. Benchmarks measure, tests assert: nothing here is a test.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "easy: Google Benchmark not found; benchmarks are not built")
  return()
endif()
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source IN LISTS bench_sources)
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE easy::easy easy_warnings benchmark::benchmark)
  target_compile_options(${name} PRIVATE -O2 ${EASY_CHECK_OPTIMIZATION})
  string(REGEX REPLACE "\\.cpp$" ".cmake" sidecar ${source})
  if(EXISTS ${sidecar})
    set(EASY_BENCH_TARGET ${name})
    include(${sidecar})
  endif()
endforeach()

# Not a Google Benchmark: a fixed-work driver for callgrind instruction counts.
add_executable(rhs_instruction_count rhs_instruction_count.cpp)
target_link_libraries(rhs_instruction_count PRIVATE easy::easy easy_warnings)
target_compile_options(rhs_instruction_count PRIVATE -O2 ${EASY_CHECK_OPTIMIZATION})
