# The demo tests (design/demos.md): every named state of every tutorial demo
# (legacy_demos/states.txt) is rendered headless through glshim's forward and core backends and
# compared with the Mesa render of the same unchanged source; the hand-checked pixels are
# asserted exactly (+-1). Also the PNG tools the tests and `./run demos` (tests/scripts/demos.sh)
# use. The demo executables come from legacy_demos/CMakeLists.txt (targets are global).
#
# ctest names:
#   demo_render.<demo>-<state>-<variant>    renders one state into build/demo-test-out/ (a
#                                           fixture: the tests below require it, so
#                                           `ctest -R demo_compare.X` renders what X needs)
#   demo_compare.<demo>-<state>-<backend>   backend vs reference: mean |diff| <= 0.5/255 and
#                                           <= 0.5 % of pixels off by > 2/255; a failure writes
#                                           <demo>-<state>-<backend>-diff.png beside the renders
#   demo_pixels.<demo>-<state>-<variant>    the pixel checks of design/demos.md
#   glut_selftest                           the headless GLUT's loop contract
# The reference is Mesa except for the states tests/demos/deviations.txt lists (a Mesa deviation
# of spec notes §10): those compare against the spec reference evaluator's render instead (today the
# list is empty; the file records why).
find_package(PNG REQUIRED)   # libpng-dev

set(GLSHIM_DEMO_TOOL_C_FLAGS -Wall -Wextra -Wpedantic $<$<BOOL:${GLSHIM_WERROR}>:-Werror>)

# glshim_demo_tool(<name>): a C tool from tests/demos/<name>.c that reads and writes PNGs.
function(glshim_demo_tool name)
  add_executable(${name} ${name}.c)
  target_compile_options(${name} PRIVATE ${GLSHIM_DEMO_TOOL_C_FLAGS})
  target_link_libraries(${name} PRIVATE PNG::PNG m)
endfunction()

#   png_probe         prints pixels of a PNG (how the hand-checked values were measured)
#   png_compare       mean |diff| and pixels off by > 2/255 between two renders, diff image
#   contact_sheet     labelled grid of scaled-down renders (out/demos/index.png)
#   demo_pixel_check  the exact pixel assertions
glshim_demo_tool(png_probe)
glshim_demo_tool(png_compare)
glshim_demo_tool(contact_sheet)
glshim_demo_tool(demo_pixel_check)

# libglshim_frame_timer.so: LD_PRELOADed by tests/scripts/demos.sh to time frames in-process.
add_library(glshim_frame_timer MODULE frame_timer.c)
target_compile_options(glshim_frame_timer PRIVATE ${GLSHIM_DEMO_TOOL_C_FLAGS})
target_link_libraries(glshim_frame_timer PRIVATE ${CMAKE_DL_LIBS})

# glut_selftest: the headless GLUT's loop contract (its header gives the command line).
add_executable(glut_selftest glut_selftest.c)
target_compile_options(glut_selftest PRIVATE ${GLSHIM_DEMO_TOOL_C_FLAGS})
target_link_libraries(glut_selftest PRIVATE glshim_glut PkgConfig::OSMESA)

set(GLSHIM_DEMO_TEST_OUT ${CMAKE_BINARY_DIR}/demo-test-out)
file(MAKE_DIRECTORY ${GLSHIM_DEMO_TEST_OUT})

add_test(NAME glut_selftest
  COMMAND glut_selftest --glut-frames 4 --glut-frame-ms 10
          "--glut-keys=a<F1><@2>b<DRAG 1,2,5,7><+1>c"
          --glut-out ${GLSHIM_DEMO_TEST_OUT}/glut_selftest.png extra-arg
  WORKING_DIRECTORY ${GLSHIM_DEMO_TEST_OUT})
set_tests_properties(glut_selftest PROPERTIES LABELS demos TIMEOUT 60)

# ---- the named states, and the ones with another reference ----------------------------------
set(states_file ${PROJECT_SOURCE_DIR}/legacy_demos/states.txt)
set(deviations_file ${CMAKE_CURRENT_SOURCE_DIR}/deviations.txt)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${states_file} ${deviations_file})

# NOTE: only the leading words are taken (string(REGEX MATCHALL) over the whole file), never
# whole lines: a line's GLUT keys may hold '[', ']' or ';', which would break CMake's lists.
file(READ ${deviations_file} text)
string(REGEX MATCHALL "(^|\n)[A-Za-z0-9_]+[ \t]+[A-Za-z0-9_-]+[ \t]+[a-z0-9]+" deviation_lines "${text}")
foreach(line IN LISTS deviation_lines)
  string(REGEX MATCH "([A-Za-z0-9_]+)[ \t]+([A-Za-z0-9_-]+)[ \t]+([a-z0-9]+)" unused "${line}")
  set(reference_of_${CMAKE_MATCH_1}-${CMAKE_MATCH_2} ${CMAKE_MATCH_3})
endforeach()

set(render_script ${PROJECT_SOURCE_DIR}/tests/scripts/render_states.sh)
set(compare_script ${PROJECT_SOURCE_DIR}/tests/scripts/demo_compare_test.sh)
set(demo_states "")
file(READ ${states_file} text)
string(REGEX MATCHALL "(^|\n)[A-Za-z0-9_]+[ \t]+[A-Za-z0-9_-]+" state_lines "${text}")
foreach(line IN LISTS state_lines)
  string(REGEX MATCH "([A-Za-z0-9_]+)[ \t]+([A-Za-z0-9_-]+)" unused "${line}")
  set(demo ${CMAKE_MATCH_1})
  set(state ${CMAKE_MATCH_2})
  # (checked against the sources, not the targets: legacy_demos/ may be added after tests/)
  if(NOT EXISTS ${PROJECT_SOURCE_DIR}/legacy_demos/${demo}.c)
    message(FATAL_ERROR "legacy_demos/states.txt: '${demo}' is not a demo (no legacy_demos/${demo}.c)")
  endif()
  list(APPEND demo_states ${demo}-${state})

  foreach(variant mesa forward core)
    set(name ${demo}-${state}-${variant})
    add_test(NAME demo_render.${name}
      COMMAND ${render_script} ${variant} --build ${CMAKE_BINARY_DIR} --out ${GLSHIM_DEMO_TEST_OUT}
              --only "^${demo}-${state}$")
    set_tests_properties(demo_render.${name} PROPERTIES
      FIXTURES_SETUP demo_${name} LABELS demos TIMEOUT 120)
  endforeach()

  set(reference mesa)
  if(DEFINED reference_of_${demo}-${state})
    set(reference ${reference_of_${demo}-${state}})
  endif()
  foreach(backend forward core)
    set(name ${demo}-${state}-${backend})
    add_test(NAME demo_compare.${name}
      COMMAND ${compare_script} --build ${CMAKE_BINARY_DIR} --out ${GLSHIM_DEMO_TEST_OUT}
              ${demo} ${state} ${backend})
    set_tests_properties(demo_compare.${name} PROPERTIES
      FIXTURES_REQUIRED "demo_${demo}-${state}-${reference};demo_${name}"
      SKIP_RETURN_CODE 77 LABELS demos TIMEOUT 60)
  endforeach()
endforeach()

# ---- the hand-checked pixels (design/demos.md), on every variant's render --------------------
# glshim_demo_pixels(<demo-state> <check>): demo_pixel_check <check> on mesa, forward and core.
function(glshim_demo_pixels demo_state check)
  if(NOT "${demo_state}" IN_LIST demo_states)
    message(FATAL_ERROR "tests/demos: no state ${demo_state} in legacy_demos/states.txt")
  endif()
  foreach(variant mesa forward core)
    set(name ${demo_state}-${variant})
    add_test(NAME demo_pixels.${name}
      COMMAND demo_pixel_check ${check} ${GLSHIM_DEMO_TEST_OUT}/${name}.png)
    set_tests_properties(demo_pixels.${name} PROPERTIES
      FIXTURES_REQUIRED demo_${name} LABELS demos TIMEOUT 60)
  endforeach()
endfunction()

glshim_demo_pixels(tutorial14_materials-default tutorial14-default)
# the lamp ball shows exactly its emission whether or not its light is on (the light is inside
# it, n.L < 0) and whatever the attenuation; without emission it is black
glshim_demo_pixels(tutorial15_lamp-lamp tutorial15-lamp)
glshim_demo_pixels(tutorial15_lamp-emission-only tutorial15-lamp)
glshim_demo_pixels(tutorial15_lamp-attenuated tutorial15-lamp)
glshim_demo_pixels(tutorial15_lamp-light-only tutorial15-dark-lamp)
