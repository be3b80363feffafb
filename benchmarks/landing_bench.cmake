# The landing benchmark reuses the Jindivik ACLS landing example's headers and data files: it
# needs nlohmann-json.
if(TARGET nlohmann_json::nlohmann_json)
  target_link_libraries(${EASY_BENCH_TARGET} PRIVATE nlohmann_json::nlohmann_json)
  target_include_directories(${EASY_BENCH_TARGET} PRIVATE
    ${PROJECT_SOURCE_DIR}/examples/jindivik_flight ${PROJECT_SOURCE_DIR}/examples/jindivik_acls_landing)
  target_compile_definitions(${EASY_BENCH_TARGET} PRIVATE
    JINDIVIK_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_flight/data/jindivik.json"
    JINDIVIK_ACLS_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_acls_landing/data/jindivik_acls.json"
    EASY_DUAL_NO_FORCED_INLINE)  # as the landing example (its CMakeLists.txt says why)
else()
  set_target_properties(${EASY_BENCH_TARGET} PROPERTIES EXCLUDE_FROM_ALL TRUE)
endif()
