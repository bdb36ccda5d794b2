# Kernel tests: glshimLightVertices on random and hand-built scenes against an independent double transcription of spec notes §1-§3, §10.
glshim_add_gtest(glshim_kernel_tests
  random_scenes_test.cpp
  rule10_test.cpp)
