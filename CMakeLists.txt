cmake_minimum_required(VERSION 3.21)
project(easy VERSION 0.1.0
  DESCRIPTION "Header-only C++20 modeling DSL after the EASY-ACLS dynamic analysis program"
  LANGUAGES CXX)

option(EASY_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(EASY_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(EASY_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
option(EASY_SANITIZE "Build tests and examples with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(EASY_WERROR "Treat warnings as errors in tests and examples" ${PROJECT_IS_TOP_LEVEL})
set(EASY_CHECK_OPTIMIZATION "" CACHE STRING
    "Optimisation flag for a build that only compile-checks the examples and benchmarks (tools/run-tests.sh: -O1); empty: their own")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED CONFIG COMPONENTS headers)

# GNUInstallDirs must come before the include directories: CMAKE_INSTALL_INCLUDEDIR is empty
# until it is included, and a fresh configure would export an include path of "".
include(GNUInstallDirs)

add_library(easy INTERFACE)
add_library(easy::easy ALIAS easy)
target_include_directories(easy INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(easy INTERFACE cxx_std_20)
target_link_libraries(easy INTERFACE Eigen3::Eigen Boost::headers)

# ---- installation: find_package(easy CONFIG) --------------------------------------------------
include(CMakePackageConfigHelpers)
install(TARGETS easy EXPORT easyTargets)
install(DIRECTORY include/easy DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT easyTargets NAMESPACE easy:: DESTINATION ${CMAKE_INSTALL_DATADIR}/easy/cmake)
configure_package_config_file(cmake/easyConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/easyConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/easy/cmake)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/easyConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/easyConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/easyConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_DATADIR}/easy/cmake)

# ---- project-internal targets -------------------------------------------------------------------
if(EASY_BUILD_TESTS OR EASY_BUILD_EXAMPLES OR EASY_BUILD_BENCHMARKS)
  include(cmake/easy_internal.cmake)
endif()
if(EASY_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(EASY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(EASY_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
