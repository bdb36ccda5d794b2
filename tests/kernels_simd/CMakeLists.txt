# SIMD kernel tests: every compiled Highway target, exact (≤ 1e-5) and fast (≤ 1e-3) against the double transcription; tails; threads.
glshim_add_gtest(glshim_kernels_simd_tests
  simd_accuracy_test.cpp
  simd_internal_test.cpp)
target_link_libraries(glshim_kernels_simd_tests PRIVATE glshim_internals)
