# Benchmarks (issue 6): kernel throughput and error (Google Benchmark), Mesa llvmpipe's own lighting, a smoke run in ctest.
if(TARGET benchmark::benchmark)
  add_executable(glshim_bench bench_kernels.cpp)
  target_link_libraries(glshim_bench PRIVATE glshim_internals benchmark::benchmark glshim_warnings)
  # Tiny-size smoke run: exercises every benchmark, no timing assertion.
  add_test(NAME bench_smoke COMMAND glshim_bench --benchmark_min_time=0.001)
  set_tests_properties(bench_smoke PROPERTIES ENVIRONMENT "GLSHIM_BENCH_VERTICES=1000;GLSHIM_THREADS=2" TIMEOUT 120)
endif()
# Links only OSMesa: Mesa's lighting natively, glshim end-to-end under glshim-run.
add_executable(glshim_mesa_bench mesa_bench.cpp)
target_compile_definitions(glshim_mesa_bench PRIVATE GL_GLEXT_PROTOTYPES)
target_link_libraries(glshim_mesa_bench PRIVATE PkgConfig::OSMESA glshim_warnings)
add_test(NAME mesa_bench_smoke COMMAND glshim_mesa_bench 2000 1)
