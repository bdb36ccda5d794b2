#!/usr/bin/env bash
# Runs a program that links no GL library and dlopens it (as SDL, GLFW and waffle do) plainly
# (Mesa lights it), with glshim preloaded, and through glshim's drop-in directory; checks the
# spec's lit value 0.84 (214/255 ±1) every time, that the dlopened handle was glshim's under glshim
# (and not without it), and glshim's stats showing the 3 vertices it lit.
#   usage: check_loader.sh LIBGLSHIM PROGRAM [RUNNER...]
set -euo pipefail
lib=$1 prog=$2
shift 2
dropin="$(dirname "$lib")/dropin"
fail() { echo "FAIL: $*"; exit 1; }
px() { sed -n 's/^pixel \([0-9]*\) .*/\1/p' <<<"$1"; }
check() {  # label, output, expect_glshim
  local label=$1 out=$2 want=$3 p
  echo "$label:"; echo "$out"
  p=$(px "$out")
  [ -n "$p" ] || fail "$label: no pixel printed"
  [ "$p" -ge 213 ] && [ "$p" -le 215 ] || fail "$label: pixel $p is not 0.84 (214 ±1)"
  grep -qx "handle_is_glshim $want" <<<"$out" || fail "$label: the dlopened handle should be glshim's: $want"
  if [ "$want" = 1 ]; then
    grep -q "glshim stats: .* backend forward vertices_lit 3 " <<<"$out" || fail "$label: glshim did not light the 3 vertices"
  fi
}
check plain "$("$@" "$prog" 2>&1)" 0
check preload "$(GLSHIM_STATS=1 "$@" env LD_PRELOAD="$lib" "$prog" 2>&1)" 1
check dropin "$(GLSHIM_STATS=1 "$@" env LD_LIBRARY_PATH="$dropin" "$prog" 2>&1)" 1
echo "ok"
