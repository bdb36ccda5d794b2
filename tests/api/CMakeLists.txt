# API-level tests of the lighting state machine: initial values, round trips, errors, push/pop.
file(GLOB API_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(API_TEST_SOURCES)
  glshim_add_gtest(glshim_api_tests ${API_TEST_SOURCES})
endif()
