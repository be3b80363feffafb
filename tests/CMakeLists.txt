# The test suite. Every tests/**/<name>_test.cpp is one GoogleTest executable and one CTest
# test; its path mirrors the header it tests. A sidecar <name>_test.cmake, if present, is
# included with EASY_TEST_TARGET set (for optional dependencies).
find_package(GTest REQUIRED)

# The test executables' optimisation flag, after the build type's (empty: the build type's
# own). tools/run-tests.sh, the README's test command, builds the release tests at -O1: they
# compile about a third faster than at -O3 and compute the same numbers (see run-tests.sh).
set(EASY_TEST_OPTIMIZATION "" CACHE STRING
    "Optimisation flag for the test executables, e.g. -O1 (empty: the build type's)")

# One precompiled header for all tests: GoogleTest, Eigen and the odeint steppers.
add_library(easy_test_pch STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/pch_anchor.cpp)
target_link_libraries(easy_test_pch PUBLIC easy_internal GTest::gtest)
target_compile_options(easy_test_pch PRIVATE ${EASY_TEST_OPTIMIZATION})
target_precompile_headers(easy_test_pch PRIVATE
  <gtest/gtest.h> <Eigen/Core> <Eigen/Dense>
  <boost/numeric/odeint/stepper/runge_kutta4.hpp>
  <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
  <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
  <boost/numeric/odeint/stepper/dense_output_runge_kutta.hpp>
  <boost/numeric/odeint/stepper/generation.hpp>)

# Instantiations the tests share instead of each compiling them (support/care_extern.hpp):
# linked into the tests that include the extern declarations.
add_library(easy_test_instances STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/care_instance.cpp)
target_link_libraries(easy_test_instances PUBLIC easy_internal)
target_compile_options(easy_test_instances PRIVATE ${EASY_TEST_OPTIMIZATION})

file(GLOB_RECURSE easy_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER easy_test_sources EXCLUDE REGEX "/(compile_fail|consumer|fuzz)/")
# The example tests (tests/examples/) run whole example models (the Jindivik ACLS landing, the
# air supply) built from components that their own unit tests already run under the sanitizers;
# instrumented at -O0 they cost minutes each (the landing test took 151 s to run alone, 2026-12-17)
# and the whole .ci/run has a 45-minute budget, so they run in the ordinary build only.
if(EASY_SANITIZE)
  list(FILTER easy_test_sources EXCLUDE REGEX "/tests/examples/")
endif()
foreach(source IN LISTS easy_test_sources)
  file(RELATIVE_PATH rel ${CMAKE_CURRENT_SOURCE_DIR} ${source})
  string(REGEX REPLACE "\\.cpp$" "" rel_noext ${rel})
  string(REPLACE "/" "." test_name ${rel_noext})
  string(REPLACE "/" "_" target ${rel_noext})
  set(target "t_${target}")
  add_executable(${target} ${source})
  target_link_libraries(${target} PRIVATE easy_internal GTest::gtest GTest::gtest_main)
  file(STRINGS ${source} uses_instances REGEX "#include \"care_extern.hpp\"")
  if(uses_instances)
    target_link_libraries(${target} PRIVATE easy_test_instances)
  endif()
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_compile_options(${target} PRIVATE ${EASY_TEST_OPTIMIZATION})
  target_precompile_headers(${target} REUSE_FROM easy_test_pch)
  add_test(NAME ${test_name} COMMAND ${target})
  set_tests_properties(${test_name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  string(REGEX REPLACE "\\.cpp$" ".cmake" sidecar ${source})
  if(EXISTS ${sidecar})
    set(EASY_TEST_TARGET ${target})
    set(EASY_TEST_NAME ${test_name})
    include(${sidecar})
  endif()
endforeach()

# The compile-time checks (compile-fail cases, header self-containment, the consumer projects)
# run in the ordinary build only: a sanitizer instruments what runs, and they test the compiler's
# verdict, which the instrumentation does not change.
if(NOT EASY_SANITIZE)
  add_subdirectory(compile_fail)
  include(${CMAKE_CURRENT_SOURCE_DIR}/support/header_checks.cmake)
  add_subdirectory(consumer)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()

# `easy_tests`: every target the suite needs (test executables, header checks, compile-fail and
# fuzz targets), without the examples and benchmarks, so that tools/run-tests.sh runs CTest
# before it compile-checks the rest.
add_custom_target(easy_tests)
function(easy_add_test_targets dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS targets)
    get_target_property(excluded ${t} EXCLUDE_FROM_ALL)
    get_target_property(type ${t} TYPE)
    if(NOT excluded AND NOT t STREQUAL "easy_tests" AND NOT type STREQUAL "INTERFACE_LIBRARY")
      add_dependencies(easy_tests ${t})
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    easy_add_test_targets(${sub})
  endforeach()
endfunction()
easy_add_test_targets(${CMAKE_CURRENT_SOURCE_DIR})
