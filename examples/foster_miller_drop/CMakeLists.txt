# The Foster-Miller trunk FM: STATIC equilibrium and load maps, the same equilibrium by
# easy::trim, the linear heave and pitch modes, and a drop of the heave-pitch vehicle.
add_executable(foster_miller_drop foster_miller_drop.cpp)
target_link_libraries(foster_miller_drop PRIVATE easy_internal)
