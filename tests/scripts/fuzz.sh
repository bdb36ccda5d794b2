#!/usr/bin/env bash
# Issue 7.2: builds the libFuzzer target (clang, ASan + UBSan, in build-fuzz/) and fuzzes GL call
# sequences for SECONDS (default 60), seeded from tests/fuzz/corpus and tests/fuzz/regressions.
# New inputs collect in build-fuzz/fuzz-corpus/. A failure (model mismatch, color outside [0,1],
# FP trap, sanitizer report, crash) leaves its input in build-fuzz/artifacts/ and exits 1: fix it,
# then copy the input to tests/fuzz/regressions/ and add a test for it.
#   tests/scripts/fuzz.sh [SECONDS]        (also: ./run fuzz [SECONDS])
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."

seconds=${1:-60}
if ! [[ "$seconds" =~ ^[0-9]+$ ]]; then
  echo "fuzz.sh: SECONDS must be a whole number, not '$seconds'" >&2
  exit 2
fi
jobs=$(nproc 2>/dev/null || echo 2)

cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DGLSHIM_SANITIZE=fuzzer >/dev/null
cmake --build build-fuzz --target glshim_gl_fuzzer -j"$jobs"

corpus=build-fuzz/fuzz-corpus
artifacts=build-fuzz/artifacts
log=build-fuzz/fuzz.log
mkdir -p "$corpus" "$artifacts"
# The sanitizer runtime is a shared library here (libglshim.so is instrumented too); libstdc++
# ahead of it in the load order is harmless.
export ASAN_OPTIONS=verify_asan_link_order=0
export UBSAN_OPTIONS=print_stacktrace=1

echo "fuzz.sh: fuzzing for ${seconds}s (log: $log)"
status=0
build-fuzz/bin/glshim_gl_fuzzer -max_total_time="$seconds" -max_len=4096 -timeout=20 -rss_limit_mb=2048 \
  -print_final_stats=1 -artifact_prefix="$artifacts/" "$corpus" tests/fuzz/corpus tests/fuzz/regressions \
  >"$log" 2>&1 || status=$?

grep -E '^stat::(number_of_executed_units|average_exec_per_sec|new_units_added|peak_rss_mb)' "$log" || true
grep -E '^#[0-9]+ +DONE' "$log" | tail -n 1 || true
if [ "$status" -ne 0 ]; then
  echo "fuzz.sh: FAILED (exit $status); the end of the log:" >&2
  grep -vE '^#[0-9]+ +(NEW|REDUCE|pulse|RELOAD)' "$log" | tail -n 40 >&2
  echo "fuzz.sh: inputs that failed: $(ls -1t "$artifacts" | head -n 3 | tr '\n' ' ')" >&2
  echo "fuzz.sh: replay one with: ASAN_OPTIONS=$ASAN_OPTIONS build-fuzz/bin/glshim_gl_fuzzer $artifacts/<file>" \
       "(GLSHIM_FUZZ_TRACE=1 lists the calls)" >&2
  exit 1
fi
echo "fuzz.sh: no failure in ${seconds}s"
