# The exported ABI: nm -D shows GL names and glshim* only (version script libglshim/api/exports.map).
add_test(NAME abi_exports
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_exports.sh $<TARGET_FILE:glshim>
          ${CMAKE_CURRENT_SOURCE_DIR}/required_symbols.txt)
