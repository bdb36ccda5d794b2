# Mesa as a second opinion (spec notes §10): an OSMesa-only oracle executable and the gtests that
# run it.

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

# Drop-in use (issue 4): the same oracle source relinked with glshim ahead of OSMesa, and the
# plain oracle run under LD_PRELOAD, against the spec reference and against Mesa.
add_executable(glshim_mesa_oracle_relinked
  mesa_oracle.cpp
  mesa_lighter.cpp
  oracle_deviations.cpp)
target_include_directories(glshim_mesa_oracle_relinked PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(glshim_mesa_oracle_relinked PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(glshim_mesa_oracle_relinked PRIVATE glshim PkgConfig::OSMESA glshim_warnings)
glshim_add_gtest(glshim_dropin_oracle_tests dropin_oracle_test.cpp)
target_compile_definitions(glshim_dropin_oracle_tests PRIVATE
  GLSHIM_MESA_ORACLE="$<TARGET_FILE:glshim_mesa_oracle>"
  GLSHIM_MESA_ORACLE_RELINKED="$<TARGET_FILE:glshim_mesa_oracle_relinked>"
  GLSHIM_LIBRARY="$<TARGET_FILE:glshim>")
add_dependencies(glshim_dropin_oracle_tests glshim_mesa_oracle glshim_mesa_oracle_relinked)
