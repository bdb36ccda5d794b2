# The test suite: every test is registered with ctest (`./run tests`).
include(GoogleTest)

# glshim_add_gtest(<name> <sources...>): a GoogleTest executable linked against libglshim.so.
function(glshim_add_gtest name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE GL_GLEXT_PROTOTYPES)
  target_link_libraries(${name} PRIVATE glshim glm::glm GTest::gtest GTest::gtest_main glshim_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# glshim_add_gtest_asan_options(<name> <gtest filter> <ASAN_OPTIONS> <sources...>): glshim_add_gtest,
# except that in the ASan build the tests matching the filter run with their own ASAN_OPTIONS
# (each use says why).
function(glshim_add_gtest_asan_options name filter options)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE GL_GLEXT_PROTOTYPES)
  target_link_libraries(${name} PRIVATE glshim glm::glm GTest::gtest GTest::gtest_main glshim_warnings)
  if(GLSHIM_SANITIZE STREQUAL "address")
    gtest_discover_tests(${name} TEST_FILTER "-${filter}" DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
    gtest_discover_tests(${name} TEST_FILTER "${filter}" DISCOVERY_TIMEOUT 60
                         PROPERTIES TIMEOUT 600 ENVIRONMENT "ASAN_OPTIONS=${options}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endfunction()

foreach(dir abi api kernels kernels_simd bench mesa geometry backends core arrays demos stress fuzz piglit programs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
