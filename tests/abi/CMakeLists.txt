# The exported ABI: nm -D shows GL names and glshim* only (version script libglshim/api/exports.map).
add_test(NAME abi_exports
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh $<TARGET_FILE:glshim>
          ${CMAKE_CURRENT_SOURCE_DIR}/required_symbols.txt)

# Packaging: cmake --install, find_package(glshim), pkg-config and the installed glshim-run.
add_test(NAME install_package COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
