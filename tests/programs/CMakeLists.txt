# Real programs natively and under glshim (`./run programs`, tests/programs/programs.py): the frame
# grabber they are run with. Not a test of the suite: the programs are Debian packages the suite
# does not install.
add_library(glshim_frame_grab MODULE frame_grab.c)
set_target_properties(glshim_frame_grab PROPERTIES PREFIX "" OUTPUT_NAME frame_grab
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests/programs)
target_link_libraries(glshim_frame_grab PRIVATE glshim_warnings ${CMAKE_DL_LIBS})
