# Every dependency is a Debian 12 package; `./run` installs them (see the README).
find_package(glm REQUIRED)            # libglm-dev
find_package(PNG REQUIRED)            # libpng-dev: glshimWritePNG
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)   # libosmesa6-dev
if(GLSHIM_BUILD_TESTS)
  find_package(GTest REQUIRED)        # libgtest-dev
endif()
find_package(hwy REQUIRED)            # libhwy-dev: SIMD lighting kernels with runtime dispatch
find_package(Threads REQUIRED)        # the lighting worker pool
find_package(Python3 REQUIRED COMPONENTS Interpreter)  # python3: cmake/gen_forwarders.py at build time
if(GLSHIM_BUILD_TESTS)
  find_package(benchmark QUIET)       # libbenchmark-dev: tests/bench (optional)
endif()
