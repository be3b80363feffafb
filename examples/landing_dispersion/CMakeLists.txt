# 1,000 dispersed Jindivik ACLS landings (easy::monte_carlo): the model and data of
# examples/jindivik_acls_landing and examples/jindivik_flight; needs nlohmann-json. With MPI also
# landing_dispersion_mpi (easy::monte_carlo_mpi).
if(NOT TARGET nlohmann_json::nlohmann_json)
  message(STATUS "easy: nlohmann_json not found; examples/landing_dispersion is not built")
  return()
endif()
set(variants landing_dispersion)
if(TARGET MPI::MPI_CXX)
  list(APPEND variants landing_dispersion_mpi)
endif()
foreach(name IN LISTS variants)
  add_executable(${name} landing_dispersion.cpp)
  target_link_libraries(${name} PRIVATE easy_internal nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples/jindivik_flight
                                             ${PROJECT_SOURCE_DIR}/examples/jindivik_acls_landing)
  target_compile_definitions(${name} PRIVATE
    JINDIVIK_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_flight/data/jindivik.json"
    JINDIVIK_ACLS_DATA="${PROJECT_SOURCE_DIR}/examples/jindivik_acls_landing/data/jindivik_acls.json"
    EASY_DUAL_NO_FORCED_INLINE)  # as the landing example (its CMakeLists.txt says why)
endforeach()
if(TARGET MPI::MPI_CXX)
  target_link_libraries(landing_dispersion_mpi PRIVATE MPI::MPI_CXX)
  target_compile_definitions(landing_dispersion_mpi PRIVATE LANDING_DISPERSION_MPI)
endif()
