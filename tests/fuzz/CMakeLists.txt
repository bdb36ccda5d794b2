# Fuzzing (issue 7.2): tests/fuzz/gl_call_fuzzer.cpp turns bytes into GL call sequences checked
# against an independent state model. In every build the committed seed corpus and the regression
# inputs (every crash the fuzzer found) replay through it as a ctest, under ASan/UBSan and TSan in
# those builds; with GLSHIM_SANITIZE=fuzzer (clang, build-fuzz, tests/scripts/fuzz.sh) the same
# source becomes the libFuzzer target.
add_executable(glshim_fuzz_replay gl_call_fuzzer.cpp replay_main.cpp)
target_include_directories(glshim_fuzz_replay PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(glshim_fuzz_replay PRIVATE GL_GLEXT_PROTOTYPES)
# Threads: the OtherThread op moves the context to a second thread and back.
find_package(Threads REQUIRED)
target_link_libraries(glshim_fuzz_replay PRIVATE glshim glshim_warnings Threads::Threads)
add_test(NAME fuzz_corpus_and_regressions
  COMMAND glshim_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus ${CMAKE_CURRENT_SOURCE_DIR}/regressions)
set_tests_properties(fuzz_corpus_and_regressions PROPERTIES TIMEOUT 600)

if(GLSHIM_SANITIZE STREQUAL "fuzzer")
  add_executable(glshim_gl_fuzzer gl_call_fuzzer.cpp)
  target_include_directories(glshim_gl_fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(glshim_gl_fuzzer PRIVATE GL_GLEXT_PROTOTYPES)
  target_link_libraries(glshim_gl_fuzzer PRIVATE glshim glshim_warnings Threads::Threads)
  target_link_options(glshim_gl_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
