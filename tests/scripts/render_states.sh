#!/usr/bin/env bash
# Renders every named state of every tutorial demo (legacy_demos/states.txt) for one variant.
#   tests/scripts/render_states.sh <mesa|forward|core|...> [--build DIR] [--out DIR] [--only REGEX]
# Runs <build>/bin/<demo>-<variant> with the state's GLUT arguments and writes
# <out>/<demo>-<state>-<variant>.png (defaults: build/, out/demos/). Exits 1 if any render fails
# or an executable is missing.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

usage() { echo "usage: $0 <variant> [--build DIR] [--out DIR] [--only REGEX]" >&2; exit 2; }
[ $# -ge 1 ] || usage
variant=$1
shift
build=$root/build
out=$root/out/demos
only=
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    *) usage ;;
  esac
done
mkdir -p "$out"
# The glshim variants differ only in the backend glshim is asked for.
case "$variant" in
  forward|core) export GLSHIM_BACKEND=$variant ;;
esac

failed=0
rendered=0
while read -r demo state rest; do
  [[ -z "$demo" || "$demo" == \#* ]] && continue
  if [ -n "$only" ] && ! [[ "$demo-$state" =~ $only ]]; then continue; fi
  exe=$build/bin/$demo-$variant
  png=$out/$demo-$state-$variant.png
  if [ ! -x "$exe" ]; then
    echo "render_states: missing $exe" >&2
    failed=1
    continue
  fi
  # The state's arguments are shell words (quoted keys), without globbing.
  set -f
  eval "args=($rest)"
  set +f
  rm -f "$png"
  if ! timeout 60 "$exe" "${args[@]}" --glut-out "$png" </dev/null >/dev/null; then
    echo "render_states: FAILED $demo $state ($variant)" >&2
    failed=1
    continue
  fi
  if [ ! -s "$png" ]; then
    echo "render_states: $demo $state ($variant) wrote no image" >&2
    failed=1
    continue
  fi
  echo "$png"
  rendered=$((rendered + 1))
done <"$root/legacy_demos/states.txt"

echo "render_states: $rendered images for '$variant' in $out" >&2
exit $failed
