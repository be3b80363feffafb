# A second build of the Jacobian benchmark for x86-64-v3 (AVX2, FMA): the exact Jacobian's
# derivative arithmetic is SIMD-bound, so the instruction set matters. The program exits at once
# on a CPU without AVX2 and FMA.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=x86-64-v3 EASY_HAVE_MARCH_X86_64_V3)
if(EASY_HAVE_MARCH_X86_64_V3)
  add_executable(jacobian_bench_x86_64_v3 ${CMAKE_CURRENT_LIST_DIR}/jacobian_bench.cpp)
  target_link_libraries(jacobian_bench_x86_64_v3 PRIVATE easy::easy easy_warnings
                        benchmark::benchmark)
  target_compile_options(jacobian_bench_x86_64_v3 PRIVATE -O2 -march=x86-64-v3 ${EASY_CHECK_OPTIMIZATION})
  target_compile_definitions(jacobian_bench_x86_64_v3 PRIVATE EASY_BENCH_X86_64_V3=1)
endif()
