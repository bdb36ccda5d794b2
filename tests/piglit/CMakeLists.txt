# Mesa's piglit (Debian package piglit) natively and under glshim: the CI selection as a test of
# the suite (plain build only: the sanitizer builds preload an instrumented library into
# uninstrumented programs). `./run piglit` runs the whole sweep (tests/scripts/piglit.sh).
if(NOT GLSHIM_SANITIZE AND EXISTS /usr/lib/x86_64-linux-gnu/piglit/bin)
  add_test(NAME piglit_ci_surfaceless_egl
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/piglit_sweep.py --lib $<TARGET_FILE:glshim>
            --selection ${CMAKE_CURRENT_SOURCE_DIR}/ci.txt --modes native,preload,dropin
            --expect ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt --out ${CMAKE_BINARY_DIR}/piglit-ci --jobs 2)
  # GLX under Xvfb: the lighting tests and a few drop-in ones.
  add_test(NAME piglit_ci_glx_xvfb
    COMMAND xvfb-run -a -s "-screen 0 1024x768x24 -noreset" ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/piglit_sweep.py
            --lib $<TARGET_FILE:glshim> --selection ${CMAKE_CURRENT_SOURCE_DIR}/ci.txt --platform glx
            --filter "light|material|dlist|texunits|shader-materials|attribs|bgra|primitive_restart|crossbar"
            --modes native,preload,dropin --expect ${CMAKE_CURRENT_SOURCE_DIR}/expected.txt
            --out ${CMAKE_BINARY_DIR}/piglit-ci-glx --jobs 2)
  set_tests_properties(piglit_ci_surfaceless_egl piglit_ci_glx_xvfb PROPERTIES TIMEOUT 1200 RUN_SERIAL TRUE)
endif()
