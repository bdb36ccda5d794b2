#!/usr/bin/env bash
# ./run mesa [SCENES]: the long sweep of glshim against Mesa's own fixed-function lighting:
# MesaCompare's random scenes read back from rendered frames, SCENES of them (default 5000; the
# suite compares 1000), then the rest of the MesaCompare and MesaDeviation tests. Mesa compiles
# every scene's shaders: about 0.2 s of CPU a scene with a cold shader cache, far less once warm.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="${GLSHIM_BUILD_DIR:-$ROOT/build}"
SCENES="${1:-5000}"
case "$SCENES" in
  ''|*[!0-9]*) echo "mesa: SCENES must be a number, not '$SCENES'" >&2; exit 2 ;;
esac
cmake --build "$BUILD" --target glshim_mesa_compare_tests glshim_mesa_oracle glshim_mesa_deviation_tests >/dev/null
echo "mesa: $SCENES rendered scenes against Mesa" >&2
GLSHIM_MESA_SCENES="$SCENES" "$BUILD/bin/glshim_mesa_compare_tests"
"$BUILD/bin/glshim_mesa_deviation_tests"
