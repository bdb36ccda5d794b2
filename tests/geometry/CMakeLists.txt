# Geometry-layer tests: immediate mode, display lists, primitive assembly and bounded memory (issue 3).
file(GLOB GEOMETRY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(GEOMETRY_TEST_SOURCES)
  # The bounded-memory tests measure peak RSS: ASan's quarantine of freed blocks (256 MiB by
  # default) would be counted as glshim's growth, so it is off for them.
  glshim_add_gtest_asan_options(glshim_geometry_tests "*BoundedMemory*"
    "verify_asan_link_order=0:quarantine_size_mb=0:thread_local_quarantine_size_kb=0" ${GEOMETRY_TEST_SOURCES})
endif()

# Dirty tracking of the lighting inputs, counted inside the context (built against the library's
# own headers, as tests/stress's reference path is).
glshim_add_gtest(glshim_derivation_tests derivations.cpp draw_predicates.cpp)
target_link_libraries(glshim_derivation_tests PRIVATE glshim_internals)
