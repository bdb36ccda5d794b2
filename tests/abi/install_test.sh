#!/usr/bin/env bash
# cmake --install into a scratch prefix, then a consumer builds against it with find_package(glshim)
# (target glshim::glshim) and with pkg-config, and glshim-run preloads the installed library.
set -euo pipefail
build=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix
cmake --install "$build" --prefix "$prefix" >/dev/null
for f in include/glshim/glshim.h bin/glshim-run; do
  [ -e "$prefix/$f" ] || { echo "FAIL: $f not installed"; exit 1; }
done
pc=$(find "$prefix" -name glshim.pc | head -1)
cfg=$(find "$prefix" -name glshimConfig.cmake | head -1)
[ -n "$pc" ] && [ -n "$cfg" ] || { echo "FAIL: glshim.pc or glshimConfig.cmake not installed"; exit 1; }

mkdir -p "$scratch/consumer"
cat > "$scratch/consumer/main.c" <<'C'
#include <GL/gl.h>
#include <glshim/glshim.h>
#include <stdio.h>
int main(void) {
    GlshimContext* c = glshimCreateContext(NULL);
    glshimMakeCurrent(c);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    float p[4] = {0, 0, 0, 1}, n[3] = {0, 0, 1}, rgba[4];
    glshimLightVertices(1, p, n, NULL, rgba, NULL, NULL, NULL);
    printf("%.2f %s\n", rgba[0], glshimVersion());
    glshimDestroyContext(c);
    return 0;
}
C
cat > "$scratch/consumer/CMakeLists.txt" <<'C'
cmake_minimum_required(VERSION 3.25)
project(consumer C)
find_package(glshim REQUIRED)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE glshim::glshim)
C
cmake -S "$scratch/consumer" -B "$scratch/consumer/build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$scratch/consumer/build" >/dev/null
libdir=$(dirname "$(find "$prefix" -name 'libglshim.so' | head -1)")
out=$(LD_LIBRARY_PATH=$libdir "$scratch/consumer/build/consumer")
[ "$out" = "0.84 0.1.0" ] || { echo "FAIL: find_package consumer printed '$out'"; exit 1; }

flags=$(PKG_CONFIG_PATH=$(dirname "$pc") pkg-config --cflags --libs glshim)
cc "$scratch/consumer/main.c" $flags -o "$scratch/consumer/pc"
out=$(LD_LIBRARY_PATH=$libdir "$scratch/consumer/pc")
[ "$out" = "0.84 0.1.0" ] || { echo "FAIL: pkg-config consumer printed '$out'"; exit 1; }

# glshim-run preloads the installed library: a program that never linked glshim sees its glshimVersion.
cat > "$scratch/consumer/probe.c" <<'C'
#include <dlfcn.h>
#include <stdio.h>
int main(void) { printf("%s\n", dlsym(RTLD_DEFAULT, "glshimVersion") ? "preloaded" : "absent"); return 0; }
C
cc "$scratch/consumer/probe.c" -o "$scratch/consumer/probe" -ldl
[ "$("$scratch/consumer/probe")" = "absent" ] || { echo "FAIL: probe sees glshim without preload"; exit 1; }
[ "$("$prefix/bin/glshim-run" "$scratch/consumer/probe")" = "preloaded" ] || { echo "FAIL: glshim-run did not preload"; exit 1; }
echo "install: find_package, pkg-config and glshim-run work from $prefix"
