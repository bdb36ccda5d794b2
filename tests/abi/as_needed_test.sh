#!/usr/bin/env bash
# Links programs the way the README says (glshim first, then the platform's library) with
# -Wl,--as-needed, Ubuntu's default: the linker drops the platform library (glshim defines every
# name the program uses), so glshim must load it itself. Each must still light its triangle to
# 0.84 (214/255 ±1), with glshim's stats showing the 3 vertices.
#   usage: as_needed_test.sh CC BUILD_DIR SOURCE_DIR
set -euo pipefail
cc=$1 build=$2 src=$3
lib=$build/lib
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# link NAME SOURCE DROPPED_LIB LIBS...: links, and checks the linker dropped DROPPED_LIB.
link() {
  local name=$1 source=$2 dropped=$3
  shift 3
  "$cc" -std=c99 -Wall -I"$src/tests/common" -o "$tmp/$name" "$source" -Wl,--as-needed -L"$lib" -lglshim "$@" -Wl,-rpath,"$lib"
  if readelf -d "$tmp/$name" | grep NEEDED | grep -q "$dropped"; then
    fail "$name: the linker kept $dropped: the test would not test --as-needed"
  fi
  echo "$name: linked with --as-needed; NEEDED: $(readelf -d "$tmp/$name" | sed -n 's/.*Shared library: \[\(.*\)\]/\1/p' | tr '\n' ' ')"
}
run() {  # name, runner...
  local name=$1 out p
  shift
  out=$(GLSHIM_STATS=1 "$@" "$tmp/$name" 2>&1) || fail "$name exited with an error: $out"
  echo "$out"
  p=$(sed -n 's/^pixel \([0-9]*\) .*/\1/p' <<<"$out")
  [ -n "$p" ] && [ "$p" -ge 213 ] && [ "$p" -le 215 ] || fail "$name: pixel '$p' is not 0.84 (214 ±1)"
  grep -q "glshim stats: .* vertices_lit 3 " <<<"$out" || fail "$name: glshim did not light the 3 vertices"
}
link osmesa "$src/tests/abi/osmesa_lit.c" libOSMesa -lOSMesa
run osmesa env
link glx "$src/tests/backends/glx_lit.c" libGL.so -lGL -lX11 -ldl
run glx xvfb-run -a -s "-screen 0 640x480x24 -noreset"
link egl "$src/tests/backends/egl_lit.c" libEGL -lEGL -lOpenGL -ldl
run egl env EGL_PLATFORM=surfaceless
echo "ok: OSMesa, GLX and EGL programs linked with --as-needed are lit by glshim"
