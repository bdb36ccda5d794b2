# Mesa as a second opinion (spec §10): an OSMesa-only oracle executable and the gtests that run it.

# The oracle links OSMesa and nothing of glshim: every gl* call in it reaches Mesa.
add_executable(glshim_mesa_oracle
  mesa_oracle.cpp
  mesa_lighter.cpp
  oracle_deviations.cpp)
target_include_directories(glshim_mesa_oracle PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(glshim_mesa_oracle PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(glshim_mesa_oracle PRIVATE PkgConfig::OSMESA glshim_warnings)

# glshim against the oracle on random scenes.
glshim_add_gtest(glshim_mesa_compare_tests mesa_compare_test.cpp)
target_compile_definitions(glshim_mesa_compare_tests PRIVATE
  GLSHIM_MESA_ORACLE="$<TARGET_FILE:glshim_mesa_oracle>")
add_dependencies(glshim_mesa_compare_tests glshim_mesa_oracle)

# One pinned test per known Mesa deviation: Mesa shows it, glshim gives the spec value.
glshim_add_gtest(glshim_mesa_deviation_tests mesa_deviations_test.cpp)
target_compile_definitions(glshim_mesa_deviation_tests PRIVATE
  GLSHIM_MESA_ORACLE="$<TARGET_FILE:glshim_mesa_oracle>")
add_dependencies(glshim_mesa_deviation_tests glshim_mesa_oracle)
