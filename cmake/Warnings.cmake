# Project-wide warning flags; GLSHIM_WERROR (on by default, and in CI) makes them errors.
add_library(glshim_warnings INTERFACE)
target_compile_options(glshim_warnings INTERFACE
  -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion -Wpedantic
  # GCC 12 reports false positives inside GLM's inlined vector constructors.
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>
  $<$<BOOL:${GLSHIM_WERROR}>:-Werror>)
