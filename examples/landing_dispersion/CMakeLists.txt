# 1,000 dispersed Jindivik ACLS landings (easy::monte_carlo): the model and data of
# examples/jindivik_acls_landing and examples/jindivik_flight; needs nlohmann-json.
if(NOT TARGET nlohmann_json::nlohmann_json)
  message(STATUS "easy: nlohmann_json not found; examples/landing_dispersion is not built")
  return()
endif()
add_executable(landing_dispersion landing_dispersion.cpp)
target_link_libraries(landing_dispersion PRIVATE easy_internal nlohmann_json::nlohmann_json)
target_include_directories(landing_dispersion PRIVATE ${PROJECT_SOURCE_DIR}/examples/jindivik_flight
                                                      ${PROJECT_SOURCE_DIR}/examples/jindivik_acls_landing)
target_compile_definitions(landing_dispersion PRIVATE
  JINDIVIK_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_flight/data/jindivik.json"
  JINDIVIK_ACLS_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_acls_landing/data/jindivik_acls.json")
