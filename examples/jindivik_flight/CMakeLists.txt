# The Jindivik in flight: trim, linear modes, closed-loop run through turbulence and shear.
# Needs nlohmann-json (Debian: nlohmann-json3-dev) for its data file.
if(NOT TARGET nlohmann_json::nlohmann_json)
  message(STATUS "easy: nlohmann_json not found; examples/jindivik_flight is not built")
  return()
endif()
# Two translation units, one model each: the airframe's trims and modes, and the closed loop
# with main. They compile in parallel (docs/build_time.md).
add_executable(jindivik_flight jindivik_flight.cpp jindivik_airframe.cpp)
target_link_libraries(jindivik_flight PRIVATE easy_internal nlohmann_json::nlohmann_json)
# EASY_DUAL_NO_FORCED_INLINE: the dual-number copies of the model (trim's and linearize's
# Jacobians) compile without forced inlining: about a quarter less compile time, the same CSV
# and report (docs/build_time.md).
target_compile_definitions(jindivik_flight PRIVATE
  JINDIVIK_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/jindivik.json" EASY_DUAL_NO_FORCED_INLINE)
# GCC 12 reports a false -Wuse-after-free inside Eigen's EigenSolver<complex> (a known GCC 12 false positive).
target_compile_options(jindivik_flight PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-use-after-free>)
