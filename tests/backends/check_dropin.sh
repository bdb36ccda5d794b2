#!/usr/bin/env bash
# Runs an unchanged GL program plainly (Mesa lights it) and with glshim preloaded (glshim lights
# it), and checks: the same lit pixel, the spec's value 0.84 (214/255 ±1), the driver's lighting
# never enabled under glshim, get-proc-address answering glshim's entry point, and glshim's
# stats showing the vertices it lit.   usage: check_dropin.sh LIBGLSHIM PROGRAM [RUNNER...]
set -euo pipefail
lib=$1 prog=$2
shift 2
plain=$("$@" "$prog")
shim=$(GLSHIM_STATS=1 "$@" env LD_PRELOAD="$lib" "$prog" 2>&1)
echo "plain:"; echo "$plain"
echo "glshim:"; echo "$shim"
fail() { echo "FAIL: $*"; exit 1; }
px() { sed -n 's/^pixel \([0-9]*\) .*/\1/p' <<<"$1"; }
p0=$(px "$plain") p1=$(px "$shim")
[ -n "$p0" ] && [ -n "$p1" ] || fail "no pixel printed"
[ "$p0" -ge 213 ] && [ "$p0" -le 215 ] || fail "Mesa's pixel $p0 is not 0.84 (214 ±1)"
[ "$p1" -ge 213 ] && [ "$p1" -le 215 ] || fail "glshim's pixel $p1 is not 0.84 (214 ±1)"
grep -qx "driver_lighting 1" <<<"$plain" || fail "the plain run should have the driver light"
grep -qx "driver_lighting 0" <<<"$shim" || fail "the driver's GL_LIGHTING was enabled under glshim"
grep -qx "program_lighting 1" <<<"$shim" || fail "the program does not see its own GL_LIGHTING"
grep -qx "procaddress_is_linked_symbol 1" <<<"$shim" || fail "get-proc-address did not return glshim's glLightfv"
grep -q "glshim stats: .* backend forward vertices_lit 3 " <<<"$shim" || fail "glshim did not light the 3 vertices"
echo "ok"
