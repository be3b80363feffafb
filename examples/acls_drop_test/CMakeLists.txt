# The ACLS drop test: a Jindivik-size vehicle on the inelastic trunk TK, trimmed, dropped at
# 2..12 ft/s. Needs nlohmann-json (Debian: nlohmann-json3-dev) for its data file.
if(NOT TARGET nlohmann_json::nlohmann_json)
  message(STATUS "easy: nlohmann_json not found; examples/acls_drop_test is not built")
  return()
endif()
add_executable(acls_drop_test acls_drop_test.cpp)
target_link_libraries(acls_drop_test PRIVATE easy_internal nlohmann_json::nlohmann_json)
target_compile_definitions(acls_drop_test PRIVATE
  ACLS_DROP_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data/acls_drop_test.json")

# The three cushion models of the seed side by side (TK, TS, AB), one translation unit each so
# that the three stiff models compile in parallel.
add_executable(acls_drop_comparison acls_drop_comparison.cpp tk_drop.cpp ts_drop.cpp ab_drop.cpp)
target_link_libraries(acls_drop_comparison PRIVATE easy_internal nlohmann_json::nlohmann_json)
target_compile_definitions(acls_drop_comparison PRIVATE ACLS_DROP_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
