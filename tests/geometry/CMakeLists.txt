# Geometry-layer tests: immediate mode, display lists, primitive assembly and bounded memory (issue 3).
file(GLOB GEOMETRY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(GEOMETRY_TEST_SOURCES)
  glshim_add_gtest(glshim_geometry_tests ${GEOMETRY_TEST_SOURCES})
endif()
