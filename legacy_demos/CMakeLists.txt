# The tutorial demos (lesson 6, tutorials 12-15): plain C99 + GL 1.x + GLUT, no glshim calls.
# Each source is built unchanged in several variants, <demo>-<variant>:
#   mesa      headless GLUT + GLU + OSMesa, no glshim: the reference render
#   forward   glshim (forward backend) ahead of the same stack        (added by the lead)
#   core      glshim (core33 backend) ahead of the same stack         (added by the lead)
#   freeglut  the system freeglut + libGL in a window (-DGLSHIM_DEMOS_FREEGLUT=ON)
# tests/scripts/render_states.sh renders every state in states.txt for one variant.
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)   # libglu1-mesa-dev

option(GLSHIM_DEMOS_FREEGLUT "Also build <demo>-freeglut against the system freeglut (needs a display)" OFF)
if(GLSHIM_DEMOS_FREEGLUT)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL)
  find_package(GLUT REQUIRED)   # freeglut3-dev
endif()

# Tutorial code is C99 with GL's float/double mix, so not glshim_warnings' -Wconversion.
set(GLSHIM_DEMO_C_FLAGS -Wall -Wextra -Wpedantic $<$<BOOL:${GLSHIM_WERROR}>:-Werror>)

# glshim_add_demo(<name> <source>): every variant of one demo.
function(glshim_add_demo name source)
  # Reference: the headless GLUT, GLU and OSMesa, all direct dependencies of the executable.
  # NOTE: OSMesa must be linked here, not only through glshim_glut: the dynamic linker binds
  # each GL name to the first of the executable's DT_NEEDED libraries that defines it, and
  # libGLU's own dependency (libOpenGL.so.0, GLVND) comes later, so GLU's calls reach OSMesa.
  add_executable(${name}-mesa ${source})
  target_compile_options(${name}-mesa PRIVATE ${GLSHIM_DEMO_C_FLAGS})
  target_link_libraries(${name}-mesa PRIVATE glshim_glut PkgConfig::GLU PkgConfig::OSMESA m)

  # glshim variants: the same source with glshim linked FIRST, so every GL name (the demo's,
  # GLU's and glshim_glut's) binds to glshim; glshim reaches OSMesa below it. The backend is
  # chosen at run time (GLSHIM_BACKEND=forward|core; tests/scripts/render_states.sh sets it).
  foreach(variant forward core)
    add_executable(${name}-${variant} ${source})
    target_compile_options(${name}-${variant} PRIVATE ${GLSHIM_DEMO_C_FLAGS})
    target_link_libraries(${name}-${variant} PRIVATE glshim glshim_glut PkgConfig::GLU PkgConfig::OSMESA m)
  endforeach()

  if(GLSHIM_DEMOS_FREEGLUT)
    add_executable(${name}-freeglut ${source})
    target_compile_options(${name}-freeglut PRIVATE ${GLSHIM_DEMO_C_FLAGS})
    target_link_libraries(${name}-freeglut PRIVATE GLUT::GLUT OpenGL::GLU OpenGL::GL m)
  endif()
endfunction()

glshim_add_demo(tutorial12_normals   tutorial12_normals.c)
glshim_add_demo(tutorial13_lights    tutorial13_lights.c)
glshim_add_demo(tutorial14_materials tutorial14_materials.c)
glshim_add_demo(tutorial15_lamp      tutorial15_lamp.c)

# The tools for checking the demos (png_probe, glut_selftest, ...) are in tests/demos/.
