# Each examples/<name>/ directory holds one runnable model: <name>.cpp plus its data files.
# The executable runs from its build directory and writes its CSV and PNG files there.
#
# EASY_CHECK_OPTIMIZATION (root CMakeLists.txt), when set, is appended to every example but the
# README's landing, which keeps the build type's flags: the README's first command builds it at
# -O3 with -Werror, and the compile check of tools/run-tests.sh must see what that build sees.
file(GLOB example_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS example_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    get_filename_component(name ${dir} NAME)
    if(EASY_CHECK_OPTIMIZATION AND NOT name STREQUAL "jindivik_acls_landing")
      set_property(DIRECTORY PROPERTY COMPILE_OPTIONS ${EASY_CHECK_OPTIMIZATION})
    else()
      set_property(DIRECTORY PROPERTY COMPILE_OPTIONS "")
    endif()
    add_subdirectory(${dir})
  endif()
endforeach()
set_property(DIRECTORY PROPERTY COMPILE_OPTIONS "")
