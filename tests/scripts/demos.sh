#!/usr/bin/env bash
# `./run demos`: renders every named state of every tutorial demo (legacy_demos/states.txt) with
# the Mesa reference and both glshim backends, compares each glshim render with its reference,
# times the renders, and writes a contact sheet and an HTML page.
#   tests/scripts/demos.sh [--build DIR] [--out DIR] [--only REGEX] [--frames K] [--no-timing]
# Writes (defaults: build/, out/demos/):
#   <out>/<demo>-<state>-<mesa|forward|core>.png   the renders (tests/scripts/render_states.sh)
#   <out>/<demo>-<state>-<backend>-diff.png        |render - reference| x 32, for a failed comparison
#   <out>/index.png    contact sheet: one row per state, columns mesa | forward | core, labelled
#   <out>/index.html   the table below with every render
#   <out>/results.txt  the table printed at the end
# The table: demo, state, backend, mean absolute difference from the reference over the RGB
# channels (1/255 units), pixels with a channel off by more than 2/255 (count and %), the largest
# channel difference, time per frame, time to the first frame, result.
# Time per frame: each state is run again for 1+K frames (default K = 20) with
# tests/demos/frame_timer.c preloaded, which ends every frame with glFinish in glutSwapBuffers
# and reads the clock: ms/frame is the median of the K intervals between frame ends (the demo's
# display callback, glshim's CPU lighting, llvmpipe drawing; no start-up, no PNG write);
# first_ms runs from the program's start to the end of its first frame (context creation,
# display lists, core's program compiles included). Wall-clock times on a shared machine.
# The reference is the Mesa render, except for states tests/demos/deviations.txt lists (a Mesa
# deviation of spec notes §10), which compare with the variant named there. A comparison passes with
# mean <= 0.5/255 and <= 0.5 % of pixels off by > 2/255 (the ctest limits).
# Exit status 1 if any render or comparison failed (everything else is still written), 2 on
# bad arguments or missing tools.
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

MAX_MEAN=0.5
MAX_OVER2_PERCENT=0.5
VARIANTS=(mesa forward core)

usage() {
  echo "usage: $0 [--build DIR] [--out DIR] [--only REGEX] [--frames K] [--no-timing]" >&2
  exit 2
}
build=$root/build
out=$root/out/demos
only=
frames=20
timing=1
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    --frames) frames=$2; shift 2 ;;
    --no-timing) timing=0; shift ;;
    *) usage ;;
  esac
done
[[ "$frames" =~ ^[1-9][0-9]*$ ]] || usage
build=$(cd "$build" 2>/dev/null && pwd) || { echo "demos: no build directory $build" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)

compare=$build/bin/png_compare
sheet=$build/bin/contact_sheet
for tool in "$compare" "$sheet"; do
  if [ ! -x "$tool" ]; then
    echo "demos: $tool is not built (tests/demos/, needs GLSHIM_BUILD_TESTS=ON)" >&2
    exit 2
  fi
done

failed=0
log() { printf 'demos: %s\n' "$*" >&2; }

# ---- the states -------------------------------------------------------------------------
demos=() states=() stateargs=()
while read -r demo state rest; do
  [[ -z "$demo" || "$demo" == \#* ]] && continue
  if [ -n "$only" ] && ! [[ "$demo-$state" =~ $only ]]; then continue; fi
  demos+=("$demo")
  states+=("$state")
  stateargs+=("$rest")
done <"$root/legacy_demos/states.txt"
n=${#demos[@]}
if [ "$n" -eq 0 ]; then
  log "no state matches '${only}'"
  exit 2
fi

# reference_for <demo> <state>: mesa, or the variant tests/demos/deviations.txt names; sets
# deviation to the reason.
reference_for() {
  local d s v why
  reference=mesa
  deviation=
  while read -r d s v why; do
    [[ -z "$d" || "$d" == \#* ]] && continue
    if [ "$d" = "$1" ] && [ "$s" = "$2" ]; then reference=$v; deviation=$why; fi
  done <"$root/tests/demos/deviations.txt"
}

# ---- render ------------------------------------------------------------------------------
rm -f "$out"/*-diff.png "$out/index.png" "$out/index.html" "$out/results.txt"
only_args=()
[ -n "$only" ] && only_args=(--only "$only")
for v in "${VARIANTS[@]}"; do
  log "rendering $n states with $v"
  if ! "$root/tests/scripts/render_states.sh" "$v" --build "$build" --out "$out" "${only_args[@]}" >/dev/null; then
    log "some $v renders FAILED"
    failed=1
  fi
done

# ---- time --------------------------------------------------------------------------------
# Each state runs once more with 1+K frames under tests/demos/frame_timer.c (LD_PRELOAD), which
# finishes every frame (glFinish) in glutSwapBuffers and records when: ms/frame is the median of
# the K frame-to-frame intervals, first_ms the time from start-up to the end of frame 1.
timer_lib=$build/lib/libglshim_frame_timer.so
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
declare -A first_ms frame_ms
if [ $timing -eq 1 ] && [ ! -f "$timer_lib" ]; then
  log "no $timer_lib: not timing"
  timing=0
fi
if [ $timing -eq 1 ]; then
  log "timing: $((1 + frames)) frames per state and variant"
  for ((i = 0; i < n; i++)); do
    demo=${demos[$i]} state=${states[$i]}
    set -f
    eval "args=(${stateargs[$i]})"
    set +f
    for v in "${VARIANTS[@]}"; do
      exe=$build/bin/$demo-$v
      key=$demo-$state-$v
      [ -x "$exe" ] || continue
      rm -f "$tmp/times.txt"
      (
        case "$v" in forward|core) export GLSHIM_BACKEND=$v ;; *) unset GLSHIM_BACKEND ;; esac
        GLSHIM_FRAME_TIMES=$tmp/times.txt LD_PRELOAD=$timer_lib \
          timeout 60 "$exe" "${args[@]}" --glut-frames $((1 + frames)) --glut-out "$tmp/frame.png" \
          </dev/null >/dev/null 2>&1
      ) || continue
      [ -s "$tmp/times.txt" ] || continue
      first_ms[$key]=$(awk '$1 == "first" { printf "%.0f", $2 }' "$tmp/times.txt")
      frame_ms[$key]=$(sort -n "$tmp/times.txt" | awk '$1 != "first" { t[n++] = $1 }
        END { if (n) printf "%.1f", (n % 2) ? t[(n - 1) / 2] : (t[n / 2 - 1] + t[n / 2]) / 2 }')
    done
  done
fi

# ---- compare -----------------------------------------------------------------------------
declare -A mean over2 pct maxd result
for ((i = 0; i < n; i++)); do
  demo=${demos[$i]} state=${states[$i]}
  reference_for "$demo" "$state"
  ref_png=$out/$demo-$state-$reference.png
  for v in "${VARIANTS[@]}"; do
    key=$demo-$state-$v
    png=$out/$key.png
    if [ ! -s "$png" ]; then
      result[$key]="FAIL (no render)"
      failed=1
      continue
    fi
    if [ "$v" = "$reference" ]; then
      if [ "$v" = mesa ]; then result[$key]=reference; else result[$key]="spec reference"; fi
      continue
    fi
    if [ "$v" = mesa ]; then
      result[$key]="(Mesa deviation: $deviation)"
      continue
    fi
    if [ ! -s "$ref_png" ]; then
      result[$key]="FAIL (no reference)"
      failed=1
      continue
    fi
    line=$("$compare" "$ref_png" "$png" --max-mean "$MAX_MEAN" --max-over2-percent "$MAX_OVER2_PERCENT" \
      --diff-on-fail "$out/$key-diff.png" 2>/dev/null)
    rc=$?
    if [[ "$line" =~ mean=([0-9.]+)\ over2=([0-9]+)\ pixels=[0-9]+\ over2_pct=([0-9.]+)\ max=([0-9]+) ]]; then
      mean[$key]=${BASH_REMATCH[1]}
      over2[$key]=${BASH_REMATCH[2]}
      pct[$key]=${BASH_REMATCH[3]}
      maxd[$key]=${BASH_REMATCH[4]}
    fi
    case $rc in
      0) result[$key]=ok ;;
      1) result[$key]=FAIL; failed=1 ;;
      *) result[$key]="FAIL (cannot compare)"; failed=1 ;;
    esac
    [ "$reference" != mesa ] && result[$key]="${result[$key]} (vs $reference: $deviation)"
  done
done

# ---- the table ---------------------------------------------------------------------------
table=$out/results.txt
{
  printf '%-21s %-22s %-8s %9s %8s %7s %4s %9s %8s  %s\n' demo state backend 'mad/255' 'px>2/255' '(%)' \
    max 'ms/frame' 'first_ms' result
  for ((i = 0; i < n; i++)); do
    demo=${demos[$i]} state=${states[$i]}
    for v in "${VARIANTS[@]}"; do
      key=$demo-$state-$v
      printf '%-21s %-22s %-8s %9s %8s %7s %4s %9s %8s  %s\n' "$demo" "$state" "$v" \
        "${mean[$key]:--}" "${over2[$key]:--}" "${pct[$key]:--}" "${maxd[$key]:--}" \
        "${frame_ms[$key]:--}" "${first_ms[$key]:--}" "${result[$key]}"
    done
  done
  echo
  echo "mad: mean |render - reference| over the RGB channels, in 1/255 (limit $MAX_MEAN);"
  echo "px>2/255: pixels with a channel off by more than 2/255 (limit $MAX_OVER2_PERCENT % of the pixels);"
  echo "max: the largest channel difference, in 1/255. The reference is Mesa (OSMesa, llvmpipe, no"
  echo "glshim) unless tests/demos/deviations.txt names a spec reference for the state."
  if [ $timing -eq 1 ]; then
    echo "ms/frame: median of $frames frame-to-frame intervals, each frame finished with glFinish"
    echo "(tests/demos/frame_timer.c); first_ms: program start to the end of the first frame."
    echo "Wall clock, $(nproc) CPUs, llvmpipe; other load on the machine shows up here."
  fi
} >"$table"
cat "$table"

# ---- the contact sheet -------------------------------------------------------------------
sheet_args=(-o "$out/index.png" --cols ${#VARIANTS[@]} --scale 3
  --title "glshim demos: columns mesa (reference), forward, core; box filter 1/3")
for ((i = 0; i < n; i++)); do
  demo=${demos[$i]} state=${states[$i]}
  for v in "${VARIANTS[@]}"; do
    key=$demo-$state-$v
    stats=reference
    if [ -n "${mean[$key]:-}" ]; then
      stats="mad ${mean[$key]} >2: ${over2[$key]} max ${maxd[$key]} ${result[$key]%% *}"
    elif [ "${result[$key]}" != reference ]; then
      stats=${result[$key]}
    fi
    sheet_args+=(--label "$demo"$'\n'"$state - $v"$'\n'"$stats")
    [[ "${result[$key]}" == FAIL* ]] && sheet_args+=(--bad)
    sheet_args+=("$out/$key.png")
  done
done
"$sheet" "${sheet_args[@]}" 2>/dev/null
rc=$?
if [ $rc -ge 2 ]; then
  log "contact sheet FAILED"
  failed=1
fi

# ---- the HTML page -----------------------------------------------------------------------
html=$out/index.html
esc() { local s=$1; s=${s//&/&amp;}; s=${s//</&lt;}; s=${s//>/&gt;}; printf '%s' "$s"; }
{
  cat <<EOF
<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>glshim demos</title>
<style>
body { font-family: sans-serif; background: #18181c; color: #ddd; }
table { border-collapse: collapse; } td, th { border: 1px solid #444; padding: 3px 6px; }
td.n { text-align: right; font-family: monospace; } .fail { color: #f55; font-weight: bold; }
img { display: block; } a { color: #9cf; }
</style></head><body>
<h1>glshim tutorial demos</h1>
<p>Every named state of <code>legacy_demos/states.txt</code> rendered headless with the Mesa
reference (OSMesa, llvmpipe, no glshim) and through glshim's forward and core backends.
mad: mean absolute difference from the reference over the RGB channels, in 1/255; px&gt;2: pixels
with a channel off by more than 2/255 (limits: mad &le; $MAX_MEAN, &le; $MAX_OVER2_PERCENT %).
ms/frame: median of $frames frame-to-frame intervals, each frame finished with glFinish
(tests/demos/frame_timer.c, preloaded); first: program start to the end of the first frame. Overall: $([ $failed -eq 0 ] && echo 'all renders and comparisons passed' || echo '<span class="fail">some renders or comparisons FAILED</span>').</p>
<p><a href="index.png">Contact sheet (index.png)</a> &middot; <a href="results.txt">results.txt</a></p>
<table>
<tr><th>demo</th><th>state</th><th>mesa</th><th>forward</th><th>core</th></tr>
EOF
  for ((i = 0; i < n; i++)); do
    demo=${demos[$i]} state=${states[$i]}
    printf '<tr><td>%s</td><td>%s</td>' "$(esc "$demo")" "$(esc "$state")"
    for v in "${VARIANTS[@]}"; do
      key=$demo-$state-$v
      cls=
      [[ "${result[$key]}" == FAIL* ]] && cls=' class="fail"'
      printf '<td><a href="%s.png"><img src="%s.png" width="213" alt="%s"></a>' "$key" "$key" "$key"
      if [ -n "${mean[$key]:-}" ]; then
        printf 'mad %s, px&gt;2 %s (%s %%), max %s<br>' "${mean[$key]}" "${over2[$key]}" "${pct[$key]}" "${maxd[$key]}"
      fi
      [ -n "${frame_ms[$key]:-}" ] && printf '%s ms/frame, first %s ms<br>' "${frame_ms[$key]}" "${first_ms[$key]}"
      printf '<span%s>%s</span>' "$cls" "$(esc "${result[$key]}")"
      [ -f "$out/$key-diff.png" ] && printf ' <a href="%s-diff.png">diff</a>' "$key"
      printf '</td>'
    done
    printf '</tr>\n'
  done
  printf '</table>\n</body></html>\n'
} >"$html"

log "wrote $out/index.png, $out/index.html, $table"
if [ $failed -ne 0 ]; then
  log "FAILED: see the table (and *-diff.png in $out)"
  exit 1
fi
exit 0
