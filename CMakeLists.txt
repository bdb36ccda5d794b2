# glshim: the OpenGL 1.x fixed-function lighting state machine, evaluated on the CPU.
cmake_minimum_required(VERSION 3.25)
project(glshim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(GLSHIM_WERROR "Treat warnings as errors" ON)
option(GLSHIM_BUILD_TESTS "Build the test suite" ON)

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)
include(cmake/Dependencies.cmake)

add_subdirectory(libglshim)
add_subdirectory(libglshim/glut)
add_subdirectory(legacy_demos)

if(GLSHIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
