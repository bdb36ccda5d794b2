# libglshim.so: the exported GL entry points and the glshim* control API.
file(GLOB_RECURSE GLSHIM_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/api/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/state/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/validate/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/geometry/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/backends/*.cpp)

add_library(glshim SHARED ${GLSHIM_SOURCES})
target_include_directories(glshim
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(glshim PRIVATE GL_GLEXT_PROTOTYPES GLM_FORCE_CTOR_INIT)
target_link_libraries(glshim PRIVATE glm::glm PNG::PNG ${CMAKE_DL_LIBS} glshim_warnings)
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
