# The landing test reuses the example's model and set-up headers and reads its data files.
if(TARGET nlohmann_json::nlohmann_json)
  target_link_libraries(${EASY_TEST_TARGET} PRIVATE nlohmann_json::nlohmann_json)
  target_include_directories(${EASY_TEST_TARGET} PRIVATE
    ${PROJECT_SOURCE_DIR}/examples/jindivik_flight ${PROJECT_SOURCE_DIR}/examples/jindivik_acls_landing)
  target_compile_definitions(${EASY_TEST_TARGET} PRIVATE
    JINDIVIK_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_flight/data/jindivik.json"
    JINDIVIK_ACLS_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_acls_landing/data/jindivik_acls.json"
    JINDIVIK_ACLS_GOLDEN="${CMAKE_CURRENT_SOURCE_DIR}/examples/jindivik_acls_landing_golden.json"
    EASY_DUAL_NO_FORCED_INLINE)  # as the landing example (examples/jindivik_acls_landing/CMakeLists.txt)
else()
  set_target_properties(${EASY_TEST_TARGET} PROPERTIES EXCLUDE_FROM_ALL TRUE)
  set_tests_properties(${EASY_TEST_NAME} PROPERTIES DISABLED TRUE)
endif()
