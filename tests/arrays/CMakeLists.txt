# Client arrays and buffer objects: pointers, interleaved formats, draws against immediate mode, lists, errors.
file(GLOB ARRAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
glshim_add_gtest(glshim_array_tests ${ARRAY_TEST_SOURCES})
