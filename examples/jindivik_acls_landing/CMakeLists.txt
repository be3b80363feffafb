# The Jindivik ACLS landing: approach, flare, touchdown on the air cushion, slide-out, stop.
# Needs nlohmann-json (Debian: nlohmann-json3-dev) for its data files.
if(NOT TARGET nlohmann_json::nlohmann_json)
  message(STATUS "easy: nlohmann_json not found; examples/jindivik_acls_landing is not built")
  return()
endif()
add_executable(jindivik_acls_landing jindivik_acls_landing.cpp)
target_link_libraries(jindivik_acls_landing PRIVATE easy_internal nlohmann_json::nlohmann_json)
target_include_directories(jindivik_acls_landing PRIVATE ${PROJECT_SOURCE_DIR}/examples/jindivik_flight)
# EASY_DUAL_NO_FORCED_INLINE: the dual-number copy of this model (trim, bdf's Jacobian) compiles
# 18 s faster at -O2 for a 5 % slower landing (docs/build_time.md); its test, dispersion and
# benchmark use the same setting, so that they measure what the example runs.
target_compile_definitions(jindivik_acls_landing PRIVATE
  JINDIVIK_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_flight/data/jindivik.json"
  JINDIVIK_ACLS_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/jindivik_acls.json" EASY_DUAL_NO_FORCED_INLINE)
# The slide-out's modes (docs/landing.md): a diagnostic driver, not built by default.
add_executable(jindivik_slide_out_modes EXCLUDE_FROM_ALL slide_out_modes.cpp)
target_link_libraries(jindivik_slide_out_modes PRIVATE easy_internal nlohmann_json::nlohmann_json)
target_include_directories(jindivik_slide_out_modes PRIVATE ${PROJECT_SOURCE_DIR}/examples/jindivik_flight)
target_compile_definitions(jindivik_slide_out_modes PRIVATE
  JINDIVIK_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_flight/data/jindivik.json"
  JINDIVIK_ACLS_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/jindivik_acls.json" EASY_DUAL_NO_FORCED_INLINE)
