# libglshim_glut.so: a headless GLUT subset on OSMesa, so the legacy demos run without a display.
# A library of its own: it exports glut* only, never a GL name, and reaches GL through whatever
# the program links first (OSMesa for the reference build, libglshim for the shimmed ones).
find_package(PNG REQUIRED)   # libpng-dev

add_library(glshim_glut SHARED
  glut_main.c
  glut_shapes.c
  glut_teapot.c)
target_include_directories(glshim_glut PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(glshim_glut PRIVATE PkgConfig::OSMESA PNG::PNG m glshim_warnings)
# The version script alone decides what is exported (glut*), so no visibility attributes.
set_target_properties(glshim_glut PROPERTIES
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
set(GLSHIM_GLUT_EXPORTS_MAP ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
target_link_options(glshim_glut PRIVATE
  -Wl,--version-script=${GLSHIM_GLUT_EXPORTS_MAP} -Wl,--no-undefined)
set_property(TARGET glshim_glut APPEND PROPERTY LINK_DEPENDS ${GLSHIM_GLUT_EXPORTS_MAP})
