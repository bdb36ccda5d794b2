# The exported ABI: nm -D shows GL names and glshim* only (version script libglshim/api/exports.map).
add_test(NAME abi_exports
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh $<TARGET_FILE:glshim>
          ${CMAKE_CURRENT_SOURCE_DIR}/required_symbols.txt)

# Packaging: cmake --install, find_package(glshim), pkg-config and the installed glshim-run.
add_test(NAME install_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})

# Link lines as a user types them, with Ubuntu's default --as-needed (OSMesa, GLX under Xvfb, EGL).
add_test(NAME link_as_needed
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/as_needed_test.sh ${CMAKE_C_COMPILER} ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(link_as_needed PROPERTIES RUN_SERIAL TRUE)
if(GLSHIM_SANITIZE)
  # The programs are plain C; the sanitizer runtime comes in with libglshim.so.
  set_tests_properties(link_as_needed PROPERTIES ENVIRONMENT "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0")
endif()

# The library's floors: each folder of libglshim/ includes only itself and the floors below it.
add_test(NAME layering COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/layers.py ${PROJECT_SOURCE_DIR}/libglshim)
