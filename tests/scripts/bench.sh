#!/usr/bin/env bash
# ./run bench: kernel throughput and error (Google Benchmark), Mesa llvmpipe and glshim end-to-end in the same run; CSV + gnuplot PNG (issue 6).
# Usage: tests/scripts/bench.sh [BUILD_DIR]   (default: build). Writes out/bench/{results.csv,immediate.csv,summary.txt,throughput-vs-error.png}.
set -euo pipefail
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
BUILD="${1:-$ROOT/build}"
OUT="$ROOT/out/bench"
mkdir -p "$OUT"
BIN="$BUILD/bin"
export LP_NUM_THREADS=0   # llvmpipe single-threaded, like glshim's one-thread figures
# Every figure is the best of several runs, on both sides, and the runs of the sides alternate:
# the machine's speed drifts from minute to minute, by a third at times, so a figure taken in one
# stretch and its comparison in another can differ by the drift alone.
# - glshim's kernels: 5 repetitions each, in random order among all the benchmarks;
# - Mesa and glshim end to end: ROUNDS rounds of Mesa then glshim, 5 timed passes per round.
ROUNDS="${GLSHIM_BENCH_ROUNDS:-3}"
"$BIN/glshim_bench" --benchmark_min_time=0.2 --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
  --benchmark_format=json --benchmark_out="$OUT/kernels.json" --benchmark_out_format=json >/dev/null
: >"$OUT/mesa.csv"
: >"$OUT/glshim_e2e.csv"
for _ in $(seq "$ROUNDS"); do
  "$BIN/glshim_mesa_bench" 1000000 5 >>"$OUT/mesa.csv"
  GLSHIM_THREADS=1 "$BIN/glshim-run" "$BIN/glshim_mesa_bench" 1000000 5 >>"$OUT/glshim_e2e.csv" 2>/dev/null || true
done
python3 - "$OUT" <<'PY'
import csv, json, sys
out = sys.argv[1]
k = json.load(open(f"{out}/kernels.json"))
def best_of_rounds(path):
    """name -> the highest M vertices/s of the rounds, as text; the names in first-seen order."""
    best = {}
    for line in open(path):
        if "," not in line: continue
        name, value = line.strip().split(",")
        if name not in best or float(value) > float(best[name]): best[name] = value
    return best
mesa = best_of_rounds(f"{out}/mesa.csv")
e2e = best_of_rounds(f"{out}/glshim_e2e.csv")
# Best repetition per benchmark (highest rate).
best = {}
rate = lambda b: b.get("items_per_second", b.get("bytes_per_second", 0))
for b in k["benchmarks"]:
    if b.get("run_type") == "aggregate" or "label" not in b: continue
    key = (b["name"], b["label"])
    if key not in best or rate(b) > rate(best[key]): best[key] = b
triad = {label: b["bytes_per_second"] for (name, label), b in best.items() if name.startswith("triad")}
bw, bw_ws, bw_mem = triad["l2"], triad["working-set"], triad["beyond-cache"]
rows = []
for (name, label), b in best.items():
    if not name.startswith("light"): continue
    scene, kernel, threads, target = label.split("/")
    mvps = b["items_per_second"] / 1e6
    roof = bw / b["bytes_per_vertex"] / 1e6
    roof_ws = bw_ws / b["bytes_per_vertex"] / 1e6
    m = float(mesa.get(scene, "nan"))
    rows.append(dict(scene=scene, kernel=kernel, threads=threads, target=target, mvps=f"{mvps:.2f}",
                     worst_err=f"{b['worst_err']:.3g}", mean_err=f"{b['mean_err']:.3g}", mesa_mvps=f"{m:.2f}",
                     ratio_to_mesa=f"{mvps / m:.2f}", bytes_per_vertex=f"{b['bytes_per_vertex']:.0f}",
                     roofline_mvps=f"{roof:.1f}", fraction_of_roofline=f"{mvps / roof:.2f}",
                     roofline_working_set_mvps=f"{roof_ws:.1f}", fraction_of_working_set_roofline=f"{mvps / roof_ws:.2f}",
                     glshim_e2e_mvps=e2e.get(scene, "nan")))
# The benchmarks ran in random order: the table goes by scene, kernel and thread count.
order = {"reference": 0, "exact": 1, "fast": 2, "one": 0, "all": 1}
rows.sort(key=lambda r: (r["scene"], order.get(r["kernel"], 9), order.get(r["threads"], 9)))
with open(f"{out}/results.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
    w.writeheader(); w.writerows(rows)
with open(f"{out}/summary.txt", "w") as f:
    f.write(f"triad bandwidth, one core, this run (12 bytes per element): {bw / 1e9:.2f} GB/s with the data in L2 (1.5 MiB), "
            f"{bw_ws / 1e9:.2f} GB/s at the bench's footprint (44 bytes × the vertex count), {bw_mem / 1e9:.2f} GB/s far beyond the caches\n")
    f.write("roofline = the L2 triad / the bytes the kernel moves per vertex; ws = the same at the bench's footprint\n")
    f.write("scene  kernel     threads  Mvert/s  worst_err  mean_err    Mesa  ratio  B/vert  roofline  of_roof  ws_roof  of_ws  e2e_glshim  e2e/Mesa\n")
    for r in rows:
        e = r["glshim_e2e_mvps"]; er = (float(e) / float(r["mesa_mvps"])) if e != "nan" else float("nan")
        f.write(f"{r['scene']:5}  {r['kernel']:9}  {r['threads']:7}  {r['mvps']:>7}  {r['worst_err']:>9}  {r['mean_err']:>8}  "
                f"{r['mesa_mvps']:>6}  {r['ratio_to_mesa']:>5}  {r['bytes_per_vertex']:>6}  {r['roofline_mvps']:>8}  "
                f"{r['fraction_of_roofline']:>7}  {r['roofline_working_set_mvps']:>7}  {r['fraction_of_working_set_roofline']:>5}  "
                f"{e:>10}  {er:8.2f}\n")
    if "unlit-colors" in mesa:
        u = float(mesa["unlit-colors"])
        f.write(f"\nllvmpipe's own pass with lighting off and a color array (what glshim hands it): {u:.2f} Mvert/s; "
                f"glshim end to end is at most 1 / (1/{u:.0f} + 1/kernel rate), as both run on one thread "
                f"(glshim with lighting off: {e2e.get('unlit-colors', 'nan')} Mvert/s)\n")
    f.write("\nimmediate mode (glBegin(GL_POINTS), glNormal3fv + glVertex3fv per vertex), one thread:\n")
    f.write("scene  Mesa_Mvert/s  glshim_Mvert/s  glshim/Mesa\n")
    for s, v in mesa.items():
        if not s.endswith("-immediate"): continue
        g = e2e.get(s, "nan")
        f.write(f"{s[:-len('-immediate')]:5}  {float(v):12.2f}  {float(g):14.2f}  {float(g) / float(v):11.2f}\n")
    f.write("\ndisplay list of the same Begin/End replayed, state unchanged, one thread:\n")
    f.write("scene  Mesa_Mvert/s  glshim_Mvert/s  glshim/Mesa\n")
    for s, v in mesa.items():
        if not s.endswith("-list"): continue
        g = e2e.get(s, "nan")
        f.write(f"{s[:-len('-list')]:5}  {float(v):12.2f}  {float(g):14.2f}  {float(g) / float(v):11.2f}\n")
imm = []
for suffix, path in (("-immediate", "immediate"), ("-list", "list")):
    imm += [dict(path=path, scene=s[:-len(suffix)], mesa_mvps=v, glshim_mvps=e2e.get(s, "nan"))
            for s, v in mesa.items() if s.endswith(suffix)]
with open(f"{out}/immediate.csv", "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=["path", "scene", "mesa_mvps", "glshim_mvps"])
    w.writeheader(); w.writerows(imm)
# gnuplot data: one block per kernel (one thread), Mesa as its own block (error: Mesa not measured here, plotted at 1e-9)
with open(f"{out}/plot.dat", "w") as f:
    for kern in ("reference", "exact", "fast"):
        f.write(f"# {kern}\n")
        for r in rows:
            if r["kernel"] == kern and r["threads"] == "one":
                f.write(f"{r['scene']} {r['mvps']} {max(float(r['worst_err']), 1e-9)}\n")
        f.write("\n\n")
    f.write("# mesa\n")
    for s, v in mesa.items():
        if "-" not in s: f.write(f"{s} {v} 1e-9\n")
PY
cat "$OUT/summary.txt"
if command -v gnuplot >/dev/null; then
  gnuplot <<GP
set terminal pngcairo size 900,600 noenhanced
set output "$OUT/throughput-vs-error.png"
set logscale xy
set xlabel "worst abs error vs the reference evaluator (double, rounded to float; floor 1e-9)"
set ylabel "M vertices/s (one thread)"
set title "glshim lighting kernels vs Mesa llvmpipe (Mesa: error not measured, drawn at 1e-9)"
set key outside
plot "$OUT/plot.dat" index 0 using 3:2:1 with labels point pt 7 offset 1,0.5 title "reference", \
     "" index 1 using 3:2:1 with labels point pt 5 offset 1,0.5 title "exact", \
     "" index 2 using 3:2:1 with labels point pt 9 offset 1,0.5 title "fast", \
     "" index 3 using 3:2:1 with labels point pt 13 ps 2 offset 1,0.5 title "Mesa llvmpipe"
GP
fi
echo "wrote $OUT/results.csv $OUT/immediate.csv $OUT/summary.txt $OUT/throughput-vs-error.png"
