#!/usr/bin/env bash
# Checks libglshim.so's dynamic symbol table: only functions the system's GL, GLX, EGL and OSMesa
# headers declare, glshim* names and dlopen (the GL libraries a program dlopens answer glshim's
# handle) are exported, and every entry point glshim must provide is there.
set -euo pipefail
lib=$1
required=$2   # file: one required symbol per line
headers="/usr/include/GL/gl.h /usr/include/GL/glext.h /usr/include/GL/glx.h /usr/include/GL/glxext.h
         /usr/include/EGL/egl.h /usr/include/EGL/eglext.h /usr/include/GL/osmesa.h"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

nm -D --defined-only "$lib" | awk '$2 ~ /^[TWBDRV]$/ {print $3}' | sed 's/@.*//' | sort -u >"$tmp/exported"
[ -s "$tmp/exported" ] || { echo "FAIL: no exported symbols in $lib"; exit 1; }

# Every function name the headers declare (a name followed by its parameter list).
# shellcheck disable=SC2086
grep -ohE '\b(gl[A-Z]|glX|egl[A-Z]|OSMesa)[A-Za-z0-9_]* *\(' $headers | sed -E 's/ *\($//' | sort -u >"$tmp/declared"
{ grep -E '^glshim[A-Z]' "$tmp/exported" || true; echo dlopen; } | sort -u >"$tmp/own"
sort -u "$tmp/declared" "$tmp/own" >"$tmp/allowed"

bad=0
while read -r s; do
  echo "FAIL: exported symbol '$s' is neither a GL, GLX, EGL or OSMesa function, glshim* nor dlopen"
  bad=1
done < <(comm -23 "$tmp/exported" "$tmp/allowed")
while read -r r; do
  [ -z "$r" ] && continue
  grep -qx "$r" "$tmp/exported" || { echo "FAIL: required symbol '$r' is not exported"; bad=1; }
done <"$required"
count=$(wc -l <"$tmp/exported")
[ $bad -eq 0 ] && echo "abi: $count exported symbols, all GL, GLX, EGL or OSMesa functions, glshim* or dlopen"
exit $bad
