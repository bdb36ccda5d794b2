# Core backend tests (issue 4): forward vs core pixels on lit scenes, the application's core state left as it was,
# legacy-only calls dropped with one warning, backend selection for driver contexts.
glshim_add_gtest(glshim_core_tests
  render_compare_test.cpp
  state_restore_test.cpp
  legacy_calls_test.cpp
  selection_test.cpp
  attrib_enables_test.cpp)
target_link_libraries(glshim_core_tests PRIVATE ${CMAKE_DL_LIBS})
