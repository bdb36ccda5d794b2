# GLSHIM_SANITIZE=address (ASan + UBSan), thread (TSan) or fuzzer (clang only: libFuzzer coverage
# + ASan + UBSan, for build-fuzz) instruments every target of the build.
set(GLSHIM_SANITIZE "" CACHE STRING "Sanitizer build: address, thread or fuzzer (empty: none)")
if(GLSHIM_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
elseif(GLSHIM_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(GLSHIM_SANITIZE STREQUAL "fuzzer")
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GLSHIM_SANITIZE=fuzzer needs clang (-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # The library and the target are instrumented alike; only the target links libFuzzer's main
  # (tests/fuzz/CMakeLists.txt).
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  # clang links its sanitizer runtime statically into executables only; libglshim.so (linked
  # with --no-undefined) takes the shared one, found through the rpath.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
                  OUTPUT_VARIABLE GLSHIM_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  get_filename_component(GLSHIM_ASAN_RUNTIME_DIR "${GLSHIM_ASAN_RUNTIME}" DIRECTORY)
  add_link_options(-fsanitize=address,undefined -shared-libasan -Wl,-rpath,${GLSHIM_ASAN_RUNTIME_DIR})
elseif(NOT GLSHIM_SANITIZE STREQUAL "")
  message(FATAL_ERROR "GLSHIM_SANITIZE must be address, thread, fuzzer or empty")
endif()
