# Backends and drop-in use: GLX under Xvfb and EGL surfaceless programs preloaded with glshim,
# headless forward contexts, driver state left as found, contexts per thread.
find_package(X11 REQUIRED)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(OPENGL REQUIRED IMPORTED_TARGET opengl)
pkg_check_modules(LIBGL REQUIRED IMPORTED_TARGET gl)

# The programs are plain GL: they do not link glshim.
add_executable(glshim_glx_lit glx_lit.c)
target_compile_options(glshim_glx_lit PRIVATE -Wall -Wextra -Werror)
target_link_libraries(glshim_glx_lit PRIVATE PkgConfig::LIBGL X11::X11 ${CMAKE_DL_LIBS})
add_executable(glshim_egl_lit egl_lit.c)
target_compile_options(glshim_egl_lit PRIVATE -Wall -Wextra -Werror)
target_link_libraries(glshim_egl_lit PRIVATE PkgConfig::EGL PkgConfig::OPENGL ${CMAKE_DL_LIBS})

add_test(NAME dropin_glx_xvfb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_dropin.sh $<TARGET_FILE:glshim> $<TARGET_FILE:glshim_glx_lit>
          xvfb-run -a -s "-screen 0 640x480x24 -noreset")
add_test(NAME dropin_egl_surfaceless
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_dropin.sh $<TARGET_FILE:glshim> $<TARGET_FILE:glshim_egl_lit>
          env EGL_PLATFORM=surfaceless)
if(GLSHIM_SANITIZE STREQUAL "address")
  # The drop-in programs are not instrumented; only the preloaded libglshim.so is. At exit
  # LeakSanitizer reports 2 × 56 bytes allocated from a module unloaded by then ("<unknown
  # module>"; LD_DEBUG=files shows Mesa's swrast_dri.so and its dependencies being unloaded), so
  # no suppression can name it: leak checking is off for these two processes only (glshim's own
  # leaks are checked by every other test).
  set_tests_properties(dropin_glx_xvfb dropin_egl_surfaceless PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0")
endif()
# Programs that link no GL library and dlopen it, as SDL (GLX) and waffle (EGL) do.
add_executable(glshim_sdl_like sdl_like.c)
target_compile_options(glshim_sdl_like PRIVATE -Wall -Wextra -Werror)
target_link_libraries(glshim_sdl_like PRIVATE X11::X11 ${CMAKE_DL_LIBS})
add_executable(glshim_waffle_like waffle_like.c)
target_compile_options(glshim_waffle_like PRIVATE -Wall -Wextra -Werror)
target_link_libraries(glshim_waffle_like PRIVATE ${CMAKE_DL_LIBS})
# They all draw the scene of tests/common/lit_triangle.h.
foreach(program glshim_glx_lit glshim_egl_lit glshim_sdl_like glshim_waffle_like)
  target_include_directories(${program} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
endforeach()
add_test(NAME dropin_sdl_like_glx_xvfb
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_loader.sh $<TARGET_FILE:glshim> $<TARGET_FILE:glshim_sdl_like>
          xvfb-run -a -s "-screen 0 640x480x24 -noreset")
add_test(NAME dropin_waffle_like_egl
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_loader.sh $<TARGET_FILE:glshim> $<TARGET_FILE:glshim_waffle_like>
          env EGL_PLATFORM=surfaceless)
if(GLSHIM_SANITIZE STREQUAL "address")
  set_tests_properties(dropin_sdl_like_glx_xvfb dropin_waffle_like_egl PROPERTIES
    ENVIRONMENT "ASAN_OPTIONS=verify_asan_link_order=0:detect_leaks=0")
endif()

# xvfb-run serialises on its display lock only with -a; keep the Xvfb tests alone.
set_tests_properties(dropin_glx_xvfb dropin_sdl_like_glx_xvfb PROPERTIES RUN_SERIAL TRUE)

glshim_add_gtest(glshim_backend_tests contexts_test.cpp direct_draw_test.cpp driver_state_test.cpp list_order_test.cpp
  instanced_draws_test.cpp large_indexed_draw_test.cpp provoking_vertex_test.cpp raster_pos_test.cpp
  selection_test.cpp)
target_link_libraries(glshim_backend_tests PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
