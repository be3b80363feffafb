# The Foster-Miller trunk FM: STATIC equilibrium and load maps, the same equilibrium by
# easy::trim, the linear heave, pitch and roll modes, and level and rolled drops of the
# heave-pitch-roll vehicle.
add_executable(foster_miller_drop foster_miller_drop.cpp)
target_link_libraries(foster_miller_drop PRIVATE easy_internal)
