#!/usr/bin/env bash
# One demo comparison test: a glshim render of one named state against its reference.
#   tests/scripts/demo_compare_test.sh [--build DIR] [--out DIR] [--render] <demo> <state> <backend>
# Compares <out>/<demo>-<state>-<backend>.png with <out>/<demo>-<state>-<ref>.png, where <ref> is
# mesa, or the variant tests/demos/deviations.txt names for a state that hits a Mesa deviation
# of spec notes §10. Passes if the mean absolute difference is at most 0.5/255 and at most 0.5 % of
# the pixels differ by more than 2/255 in some channel; on failure writes the amplified
# difference <out>/<demo>-<state>-<backend>-diff.png. A missing reference is a failure.
# ctest renders both images first (fixtures, tests/demos/CMakeLists.txt); --render renders them
# here instead (tests/scripts/render_states.sh). Defaults: build/, build/demo-test-out/.
# Exit status: 0 pass, 1 fail, 77 skipped (the backend is itself the reference for this state).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

MAX_MEAN=0.5          # 1/255 units
MAX_OVER2_PERCENT=0.5 # of the pixels

usage() { echo "usage: $0 [--build DIR] [--out DIR] [--render] <demo> <state> <backend>" >&2; exit 2; }
build=$root/build
out=
render=0
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --render) render=1; shift ;;
    -*) usage ;;
    *) args+=("$1"); shift ;;
  esac
done
[ ${#args[@]} -eq 3 ] || usage
demo=${args[0]} state=${args[1]} backend=${args[2]}
out=${out:-$build/demo-test-out}

# The reference: Mesa, unless the state is listed as hitting a Mesa deviation.
ref=mesa
reason=
while read -r d s v why; do
  [[ -z "$d" || "$d" == \#* ]] && continue
  if [ "$d" = "$demo" ] && [ "$s" = "$state" ]; then ref=$v; reason=$why; fi
done <"$root/tests/demos/deviations.txt"
if [ "$ref" = "$backend" ]; then
  echo "SKIP: $demo $state: $backend is the spec reference here (Mesa deviation: $reason)"
  exit 77
fi
if [ -n "$reason" ]; then echo "$demo $state hits a Mesa deviation ($reason): comparing against $ref"; fi

if [ $render -eq 1 ]; then
  for v in "$ref" "$backend"; do
    "$root/tests/scripts/render_states.sh" "$v" --build "$build" --out "$out" \
      --only "^$demo-$state\$" >/dev/null || true
  done
fi

ref_png=$out/$demo-$state-$ref.png
png=$out/$demo-$state-$backend.png
diff_png=$out/$demo-$state-$backend-diff.png
rm -f "$diff_png"
if [ ! -s "$ref_png" ]; then
  echo "FAIL: the reference $ref_png is missing (did the $ref render fail?)"
  exit 1
fi
if [ ! -s "$png" ]; then
  echo "FAIL: $png is missing (did the $backend render fail?)"
  exit 1
fi
compare=$build/bin/png_compare
if [ ! -x "$compare" ]; then
  echo "FAIL: $compare is not built"
  exit 1
fi

echo "$demo $state: $backend against $ref (limits: mean <= $MAX_MEAN/255, <= $MAX_OVER2_PERCENT % of pixels off by > 2/255)"
set +e
"$compare" "$ref_png" "$png" --max-mean "$MAX_MEAN" --max-over2-percent "$MAX_OVER2_PERCENT" \
  --diff-on-fail "$diff_png"
rc=$?
set -e
if [ $rc -eq 0 ]; then
  echo "PASS"
  exit 0
fi
echo "FAIL (png_compare exit $rc); difference image: $diff_png"
exit 1
