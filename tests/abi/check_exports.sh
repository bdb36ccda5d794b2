#!/usr/bin/env bash
# Checks libglshim.so's dynamic symbol table: only GL entry points declared by the GL headers and
# glshim* names are exported, and every entry point glshim must provide is there.
set -euo pipefail
lib=$1
required=$2   # file: one required symbol per line
headers="/usr/include/GL/gl.h /usr/include/GL/glext.h"

exported=$(nm -D --defined-only "$lib" | awk '$2 ~ /^[TWBDRV]$/ {print $3}' | sed 's/@.*//' | sort -u)
[ -n "$exported" ] || { echo "FAIL: no exported symbols in $lib"; exit 1; }

gl_names=$(grep -ohE 'APIENTRY +gl[A-Za-z0-9_]+ *\(' $headers | sed -E 's/APIENTRY +//; s/ *\(//' | sort -u)

bad=0
for s in $exported; do
  case "$s" in
    glshim[A-Z]*) continue ;;
    # interposed for context tracking and get-proc-address (README: relinking and preloading)
    OSMesaMakeCurrent|OSMesaDestroyContext|OSMesaGetProcAddress) continue ;;
    OSMesaCreateContext|OSMesaCreateContextExt|OSMesaCreateContextAttribs) continue ;;
    eglMakeCurrent|eglDestroyContext|eglGetProcAddress) continue ;;
    glXMakeCurrent|glXMakeContextCurrent|glXDestroyContext|glXGetProcAddress|glXGetProcAddressARB) continue ;;
  esac
  if ! grep -qx "$s" <<<"$gl_names"; then
    echo "FAIL: exported symbol '$s' is neither a GL entry point nor glshim*"
    bad=1
  fi
done
while read -r r; do
  [ -z "$r" ] && continue
  grep -qx "$r" <<<"$exported" || { echo "FAIL: required symbol '$r' is not exported"; bad=1; }
done < "$required"
count=$(wc -w <<<"$exported")
[ $bad -eq 0 ] && echo "abi: $count exported symbols, all GL entry points or glshim*"
exit $bad
