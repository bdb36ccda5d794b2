# Issue 7: numerical stress (spec notes §7, §10), hostile use of the API
# (GL 2.1 §2.5, §2.6.3, §5.4, §6.1.15), and contexts on several threads. The numerical tests are
# built twice: as they are, and with GLSHIM_STRESS_TRAPS, where every library call runs with
# invalid, divide-by-zero and overflow traps unmasked (a SIGFPE inside glshim is a failure naming
# the call).
set(GLSHIM_STRESS_NUMERIC_SOURCES numeric_stress_test.cpp hostile_values_test.cpp)

glshim_add_gtest(glshim_stress_tests ${GLSHIM_STRESS_NUMERIC_SOURCES} hostile_use_test.cpp one_answer_test.cpp
  reference_path.cpp)
# The scalar reference evaluator is also called directly (the SIMD kernels take every finite state).
target_link_libraries(glshim_stress_tests PRIVATE glshim_internals)
target_compile_definitions(glshim_stress_tests PRIVATE GLSHIM_STRESS_REFERENCE)

# The same numerical tests with FP traps: glshim_add_gtest's settings, its own ctest prefix.
add_executable(glshim_stress_fp_trap_tests ${GLSHIM_STRESS_NUMERIC_SOURCES})
target_include_directories(glshim_stress_fp_trap_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(glshim_stress_fp_trap_tests PRIVATE GL_GLEXT_PROTOTYPES GLSHIM_STRESS_TRAPS)
target_link_libraries(glshim_stress_fp_trap_tests PRIVATE glshim glm::glm GTest::gtest GTest::gtest_main glshim_warnings)
gtest_discover_tests(glshim_stress_fp_trap_tests TEST_PREFIX "fptraps." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# Two threads, each with its own context, lighting at once, with context switches, and context
# lifetime under misuse (issue 18.4) (TSan's target). The test that bounds the address space with
# RLIMIT_AS is skipped under sanitizers, which reserve terabytes of it.
glshim_add_gtest(glshim_thread_tests threads_test.cpp context_lifetime_test.cpp)
find_package(Threads REQUIRED)
target_link_libraries(glshim_thread_tests PRIVATE Threads::Threads)
if(NOT GLSHIM_SANITIZE STREQUAL "")
  target_compile_definitions(glshim_thread_tests PRIVATE GLSHIM_TEST_UNDER_SANITIZER)
endif()

# Resident-set bounds of lists and caches (issue 18.2): their own executable, so that nothing
# else the process did counts; skipped under sanitizers, whose shadow memory is resident too.
glshim_add_gtest(glshim_memory_tests memory_bounds_test.cpp)
if(NOT GLSHIM_SANITIZE STREQUAL "")
  target_compile_definitions(glshim_memory_tests PRIVATE GLSHIM_TEST_UNDER_SANITIZER)
endif()

# Out of memory on every path (issue 18.1): each case in a child process under an address-space
# cap; skipped under sanitizers (their shadow memory reserves more than any cap).
glshim_add_gtest(glshim_out_of_memory_tests out_of_memory_test.cpp)
if(NOT GLSHIM_SANITIZE STREQUAL "")
  target_compile_definitions(glshim_out_of_memory_tests PRIVATE GLSHIM_TEST_UNDER_SANITIZER)
endif()
