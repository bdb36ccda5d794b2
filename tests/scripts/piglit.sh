#!/usr/bin/env bash
# ./run piglit: the whole sweep of Mesa's piglit GL tests (tests/piglit/sweep.txt) natively, with
# glshim preloaded and through glshim's drop-in directory, on the surfaceless EGL platform and on
# GLX under Xvfb; prints each platform's table and every test that passes natively but not under
# glshim, and writes out/piglit/<platform>/results.csv.
# Usage: tests/scripts/piglit.sh [surfaceless_egl|glx|both] [extra piglit_sweep.py options...]
#   (GLSHIM_BACKEND=core in the environment runs glshim's contexts with the core backend)
set -uo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="${GLSHIM_BUILD_DIR:-$ROOT/build}"
which=${1:-both}
[ $# -gt 0 ] && shift
OUT="$ROOT/out/piglit"
mkdir -p "$OUT"
status=0
sweep() {  # platform, runner...
  local platform=$1
  shift
  echo "== piglit, $platform =="
  "$@" python3 "$ROOT/tests/piglit/piglit_sweep.py" --lib "$BUILD/lib/libglshim.so" \
    --selection "$ROOT/tests/piglit/sweep.txt" --platform "$platform" --modes native,preload,dropin \
    --expect "$ROOT/tests/piglit/expected.txt" --out "$OUT/$platform" ${GLSHIM_BACKEND:+--backend "$GLSHIM_BACKEND"} "${EXTRA[@]}" \
    | tee "$OUT/$platform/summary.txt.tmp"
  local rc=${PIPESTATUS[0]}
  mv "$OUT/$platform/summary.txt.tmp" "$OUT/$platform/summary.txt"
  [ "$rc" -eq 0 ] || status=1
}
EXTRA=("$@")
mkdir -p "$OUT/surfaceless_egl" "$OUT/glx"
case "$which" in
  surfaceless_egl) sweep surfaceless_egl env ;;
  glx) sweep glx xvfb-run -a -s "-screen 0 1024x768x24 -noreset" ;;
  both) sweep surfaceless_egl env; sweep glx xvfb-run -a -s "-screen 0 1024x768x24 -noreset" ;;
  *) echo "usage: ./run piglit [surfaceless_egl|glx|both] [piglit_sweep.py options]" >&2; exit 2 ;;
esac
exit $status
