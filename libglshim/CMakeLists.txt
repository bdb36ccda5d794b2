# libglshim.so: the exported GL entry points and the glshim* control API.
#
# libglshim.so is built floor by floor, bottom first (README: Layout). Each floor's sources
# compile with one include directory that holds only that floor and the floors below it (links
# in the build tree to the source folders), so an include of a floor above does not compile; the
# headers only upper floors include are checked by the layering test (tests/abi/layers.py).
set(GLSHIM_FLOORS support state validate kernels backends geometry api)

# glshim_floor(<target> <floor>): compile <target> as part of <floor>.
function(glshim_floor target floor)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/floors/${floor})
  file(MAKE_DIRECTORY ${dir})
  foreach(f IN LISTS GLSHIM_FLOORS)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${dir}/${f} SYMBOLIC)
    if(f STREQUAL floor)
      break()
    endif()
  endforeach()
  target_include_directories(${target} PRIVATE ${dir} ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(${target} PRIVATE GL_GLEXT_PROTOTYPES GLM_FORCE_CTOR_INIT)
  target_link_libraries(${target} PRIVATE glm::glm glshim_warnings)
  set_target_properties(${target} PROPERTIES
    POSITION_INDEPENDENT_CODE ON
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
endfunction()

# One object library per floor below api (api is libglshim.so's own sources).
foreach(floor support state validate kernels backends geometry)
  file(GLOB_RECURSE GLSHIM_FLOOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${floor}/*.cpp)
  add_library(glshim_${floor} OBJECT ${GLSHIM_FLOOR_SOURCES})
  glshim_floor(glshim_${floor} ${floor})
endforeach()
target_link_libraries(glshim_kernels PRIVATE hwy::hwy)
target_link_libraries(glshim_backends PRIVATE PNG::PNG)

# glshim_lighting: derived lighting, the reference evaluator and the SIMD kernels (one object per
# Highway target, dispatched at run time). Static and PIC: linked into libglshim.so, and into the
# kernel tests and benchmarks, which call its internals directly.
add_library(glshim_lighting STATIC $<TARGET_OBJECTS:glshim_validate> $<TARGET_OBJECTS:glshim_kernels>)
target_link_libraries(glshim_lighting PUBLIC glm::glm hwy::hwy Threads::Threads)

# glshim_internals: every floor's headers, for the tests that reach inside (never the library's
# own sources).
add_library(glshim_internals INTERFACE)
target_include_directories(glshim_internals INTERFACE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_compile_definitions(glshim_internals INTERFACE GL_GLEXT_PROTOTYPES GLM_FORCE_CTOR_INIT)
target_link_libraries(glshim_internals INTERFACE glshim_lighting)

# The forwarders: one weak exported wrapper per function the system's GL, GLX, EGL and OSMesa
# headers declare (cmake/gen_forwarders.py); glshim's own definitions replace them at link time.
set(GLSHIM_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GLSHIM_FORWARDERS
  ${GLSHIM_GENERATED_DIR}/gl_forwarders.cpp ${GLSHIM_GENERATED_DIR}/glx_forwarders.cpp
  ${GLSHIM_GENERATED_DIR}/egl_forwarders.cpp ${GLSHIM_GENERATED_DIR}/osmesa_forwarders.cpp)
add_custom_command(OUTPUT ${GLSHIM_FORWARDERS}
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/cmake/gen_forwarders.py
          --cxx ${CMAKE_CXX_COMPILER} --out-dir ${GLSHIM_GENERATED_DIR}
  DEPENDS ${PROJECT_SOURCE_DIR}/cmake/gen_forwarders.py
  COMMENT "Generating glshim's forwarders from the system's GL, GLX, EGL and OSMesa headers"
  VERBATIM)
# Thousands of small wrappers: no debug information needed to step through them.
set_source_files_properties(${GLSHIM_FORWARDERS} PROPERTIES COMPILE_OPTIONS "-g0")

file(GLOB_RECURSE GLSHIM_API_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp)
add_library(glshim SHARED ${GLSHIM_API_SOURCES} ${GLSHIM_FORWARDERS}
  $<TARGET_OBJECTS:glshim_support> $<TARGET_OBJECTS:glshim_state> $<TARGET_OBJECTS:glshim_backends>
  $<TARGET_OBJECTS:glshim_geometry>)
glshim_floor(glshim api)
target_include_directories(glshim PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(glshim PRIVATE glshim_lighting PNG::PNG ${CMAKE_DL_LIBS})
set_target_properties(glshim PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})
# Only GL names and glshim* leave the library (checked by the abi test with nm -D).
set(GLSHIM_EXPORTS_MAP ${CMAKE_CURRENT_SOURCE_DIR}/api/exports.map)
target_link_options(glshim PRIVATE
  -Wl,--version-script=${GLSHIM_EXPORTS_MAP} -Wl,--no-undefined)
set_property(TARGET glshim APPEND PROPERTY LINK_DEPENDS ${GLSHIM_EXPORTS_MAP})

# The drop-in directory: the GL libraries' sonames resolving to glshim, for LD_LIBRARY_PATH use
# (glshim then loads the vendor libraries by their real paths: backends/forward/driver_libraries.cpp).
set(GLSHIM_DROPIN_NAMES libGL.so.1 libOpenGL.so.0 libGLX.so.0 libEGL.so.1 libOSMesa.so.8)
set(GLSHIM_DROPIN_COMMANDS)
foreach(n ${GLSHIM_DROPIN_NAMES})
  list(APPEND GLSHIM_DROPIN_COMMANDS COMMAND ${CMAKE_COMMAND} -E create_symlink ../libglshim.so.${PROJECT_VERSION_MAJOR}
       ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/dropin/${n})
endforeach()
add_custom_command(TARGET glshim POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/dropin ${GLSHIM_DROPIN_COMMANDS}
  VERBATIM)

# glshim-run: preloads the library for an unchanged program (build tree and installed copies).
# (the library is found relative to the script, so both trees can move)
file(RELATIVE_PATH GLSHIM_RUN_LIBRARY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}
     ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/libglshim.so.${PROJECT_VERSION_MAJOR})
file(RELATIVE_PATH GLSHIM_RUN_DROPIN ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${CMAKE_LIBRARY_OUTPUT_DIRECTORY}/dropin)
configure_file(glshim-run.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/glshim-run @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

# Installation: library, header, pkg-config file, CMake package, glshim-run.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
add_library(glshim::glshim ALIAS glshim)
target_include_directories(glshim INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
install(TARGETS glshim EXPORT glshimTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(n ${GLSHIM_DROPIN_NAMES})
  install(CODE "file(MAKE_DIRECTORY \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/glshim/dropin\")
    file(CREATE_LINK ../../libglshim.so.${PROJECT_VERSION_MAJOR}
         \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/glshim/dropin/${n}\" SYMBOLIC)")
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/include/glshim/glshim.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/glshim)
install(EXPORT glshimTargets NAMESPACE glshim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glshim)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/glshimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/glshimConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glshim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/glshimConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glshimConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/glshimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/glshim)
file(RELATIVE_PATH GLSHIM_PC_TO_PREFIX ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
configure_file(${PROJECT_SOURCE_DIR}/cmake/glshim.pc.in ${CMAKE_CURRENT_BINARY_DIR}/glshim.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/glshim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH GLSHIM_RUN_LIBRARY ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/libglshim.so.${PROJECT_VERSION_MAJOR})
file(RELATIVE_PATH GLSHIM_RUN_DROPIN ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/glshim/dropin)
configure_file(glshim-run.in ${CMAKE_CURRENT_BINARY_DIR}/glshim-run.installed @ONLY)
install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/glshim-run.installed DESTINATION ${CMAKE_INSTALL_BINDIR} RENAME glshim-run)

# dispatch.cpp instantiates the kernel for every Highway target and key shape: GCC's variable
# tracking for -g gives up on functions of that size and compiles them a second time without it.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/kernels/dispatch.cpp PROPERTIES
    COMPILE_OPTIONS "-fno-var-tracking-assignments")
endif()
