#!/usr/bin/env bash
# ./run programs: real GL programs from Debian (tests/programs/programs.txt: xscreensaver's GL
# hacks and a few games) under Xvfb, natively and under glshim (preloaded and as the drop-in
# libGL), one frame of each compared pixel by pixel (tests/programs/programs.py). Installs the
# programs' packages first (they are not the suite's). Writes out/programs/: summary.txt and, per
# program and mode, native | glshim | difference images and the logs.
# Usage: tests/scripts/programs.sh [programs.py options, e.g. --filter gears --modes native,preload]
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="${GLSHIM_BUILD_DIR:-$ROOT/build}"
PROGRAM_PACKAGES=(xscreensaver-gl xscreensaver-gl-extra chromium-bsu foobillardplus neverball
                  extremetuxracer xvfb xauth)
missing=()
for p in "${PROGRAM_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -ne 0 ]; then
  sudo=()
  [ "$(id -u)" -eq 0 ] || sudo=(sudo)
  echo "programs: installing ${missing[*]}" >&2
  "${sudo[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
cmake --build "$BUILD" --target glshim_frame_grab >/dev/null
# -noreset: a program that opens and closes a display before its own (SDL 1.2 does) must not
# meet a server in the middle of resetting.
exec xvfb-run -a -s "-screen 0 1024x768x24 -noreset" \
  python3 "$ROOT/tests/programs/programs.py" --build "$BUILD" --out "$ROOT/out/programs" "$@"
