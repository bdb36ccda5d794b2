#!/usr/bin/env python3
"""Runs Mesa's piglit GL tests natively and under glshim, and compares.

Each selected test (from piglit's opengl.xml.gz list, with its own arguments) runs once per mode:
  native   plainly: Mesa alone
  preload  LD_PRELOAD=libglshim.so (what glshim-run does)
  dropin   LD_LIBRARY_PATH=<build>/lib/dropin: libGL/libOpenGL/libGLX/libEGL/libOSMesa resolve
           to glshim, which loads the vendor libraries itself (the test binary "relinked")
on one platform (PIGLIT_PLATFORM=surfaceless_egl, or glx under Xvfb), with GLSHIM_BACKEND from
--backend when given. It prints pass/fail/skip/crash counts per mode and every test that passes
natively but not under glshim, and writes every result to --out as CSV.

usage: piglit_sweep.py --lib build/lib/libglshim.so [--selection all|FILE] [--modes native,preload,dropin]
                       [--platform surfaceless_egl|glx] [--jobs N] [--timeout S] [--out DIR]
                       [--backend forward|core] [--filter REGEX] [--expect FILE] [--baseline CSV]
                       [--lit-report REGEX]
--expect names the runs allowed to end otherwise than the native run ("test mode status # why");
--baseline takes the native results of an earlier run's results.csv instead of running them.
--lit-report lists the tests it matches (default light|material) with the vertices glshim lit in
each mode (GLSHIM_STATS), which results.csv also has for every run (glshim_lit).
The exit status is 1 when a test that passes natively does not pass under glshim (and is not
expected not to), 2 when piglit is missing.
"""
import argparse
import ast
import concurrent.futures
import csv
import gzip
import json
import os
import re
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

PIGLIT_ROOT = "/usr/lib/x86_64-linux-gnu/piglit"
ORDER = ["pass", "warn", "fail", "crash", "timeout", "skip"]


def load_tests():
    """Every GL test of piglit's opengl profile: name -> (argv, run_concurrent, platforms)."""
    path = os.path.join(PIGLIT_ROOT, "tests", "opengl.xml.gz")
    root = ET.fromstring(gzip.open(path).read())
    tests = {}
    for t in root:
        if t.get("type") not in ("gl", "gl_builtin"):
            continue
        opts = {o.get("name"): o.get("value") for o in t if o.get("name")}
        if "command" not in opts:
            continue
        argv = ast.literal_eval(opts["command"])  # a Python list literal in piglit's own list
        concurrent_ = opts.get("run_concurrent", "True") == "True"
        req = ast.literal_eval(opts["require_platforms"]) if "require_platforms" in opts else []
        exc = ast.literal_eval(opts["exclude_platforms"]) if "exclude_platforms" in opts else []
        tests[t.get("name")] = (argv, concurrent_, req, exc)
    return tests


def applies(test, platform):
    _, _, req, exc = test
    if req and platform not in req:
        return False
    return platform not in exc


def parse_result(out, rc):
    """piglit's status of one run (its PIGLIT: lines; a signal is a crash)."""
    result = None
    subtests = {}
    for line in out.splitlines():
        if not line.startswith("PIGLIT:"):
            continue
        try:
            d = json.loads(line[7:])
        except ValueError:
            continue
        if "result" in d:
            result = d["result"]
        if "subtest" in d:
            subtests.update(d["subtest"])
    if rc < 0 or rc in (128 + signal.SIGSEGV, 128 + signal.SIGABRT, 128 + signal.SIGBUS):
        return "crash"
    if result is None and subtests:
        result = max(subtests.values(), key=lambda s: ORDER.index(s) if s in ORDER else 2)
    if result is None:
        return "crash" if rc != 0 else "fail"
    return result if result in ORDER else "fail"


def run_one(name, test, mode, args):
    argv, concurrent_, _, _ = test
    cmd = [os.path.join(PIGLIT_ROOT, "bin", argv[0])] + argv[1:] + (["-auto", "-fbo"] if concurrent_ else ["-auto"])
    env = dict(os.environ)
    env["PIGLIT_PLATFORM"] = args.platform
    env.pop("LD_PRELOAD", None)
    if args.backend:
        env["GLSHIM_BACKEND"] = args.backend
    if mode != "native":
        env["GLSHIM_STATS"] = "1"  # what glshim lit, per context, at exit (glshim_lit in results.csv)
    if mode == "preload":
        env["LD_PRELOAD"] = os.path.abspath(args.lib)
    elif mode == "dropin":
        dropin = os.path.join(os.path.dirname(os.path.abspath(args.lib)), "dropin")
        env["LD_LIBRARY_PATH"] = dropin + (":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    start = time.monotonic()
    if not os.path.exists(cmd[0]):
        return name, mode, "skip", 0.0, "piglit_sweep: %s is not in Debian's piglit package" % argv[0]
    try:
        p = subprocess.run(cmd, cwd=PIGLIT_ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=args.timeout, errors="replace")
        status = parse_result(p.stdout, p.returncode)
        out = p.stdout
    except subprocess.TimeoutExpired as e:
        status = "timeout"
        out = e.stdout.decode(errors="replace") if isinstance(e.stdout, bytes) else (e.stdout or "")
    return name, mode, status, time.monotonic() - start, out


def select(tests, selection, platform, regex):
    """The tests a selection file names: each line a test name ending in "$", or a prefix of names
    (a whole group: "spec@!opengl 1.0@"); "#" starts a comment."""
    if selection == "all":
        names = sorted(tests)
    else:
        exact, prefixes = [], []
        with open(selection) as f:
            for line in f:
                line = line.split("#", 1)[0].strip()
                if line.endswith("$"):
                    exact.append(line[:-1])
                elif line:
                    prefixes.append(line)
        missing = [n for n in exact if n not in tests]
        if missing:
            sys.exit("piglit_sweep: not in piglit's list: " + ", ".join(missing[:5]))
        names = sorted(set(exact) | {n for n in tests if any(n.startswith(p) for p in prefixes)})
    names = [n for n in names if applies(tests[n], platform)]
    if regex:
        names = [n for n in names if re.search(regex, n)]
    return names


def reason(out):
    """A one-line reason from a failing run's output (its last meaningful line)."""
    lines = [l.strip() for l in out.splitlines()
             if l.strip() and not l.startswith("PIGLIT:") and not l.startswith("glshim stats:")]
    return (lines[-1] if lines else "")[:160]


def vertices_lit(out):
    """The vertices glshim lit in one run, summed over its contexts (GLSHIM_STATS lines)."""
    return sum(int(m.group(1)) for m in re.finditer(r"^glshim stats: .* vertices_lit (\d+) ", out, re.M))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lib", required=True)
    ap.add_argument("--selection", default="all")
    ap.add_argument("--modes", default="native,preload,dropin")
    ap.add_argument("--platform", default="surfaceless_egl")
    ap.add_argument("--backend", default="")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=float, default=120)
    ap.add_argument("--filter", default="")
    ap.add_argument("--out", default="")
    ap.add_argument("--expect", default="", help="file of 'name mode status' lines a test allows instead of pass")
    ap.add_argument("--baseline", default="", help="results.csv whose native results stand for this run's")
    ap.add_argument("--lit-report", default="light|material",
                    help="tests (regex) whose vertices glshim lit are listed after the table ('' for none)")
    args = ap.parse_args()
    if not os.path.isdir(PIGLIT_ROOT):
        print("piglit_sweep: piglit is not installed (Debian package piglit)", file=sys.stderr)
        return 2
    tests = load_tests()
    names = select(tests, args.selection, args.platform, args.filter)
    modes = args.modes.split(",")
    results = {}
    outputs = {}
    if args.baseline:
        with open(args.baseline) as f:
            for row in csv.DictReader(f):
                if row["mode"] == "native" and row["test"] in tests:
                    results[(row["test"], "native")] = (row["status"], float(row["seconds"]))
                    outputs[(row["test"], "native")] = row["reason"]
        names = [n for n in names if (n, "native") in results]
        if "native" not in modes:
            modes = ["native"] + modes
    t0 = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futs = [pool.submit(run_one, n, tests[n], m, args) for n in names for m in modes if (n, m) not in results]
        for k, f in enumerate(concurrent.futures.as_completed(futs)):
            name, mode, status, secs, out = f.result()
            results[(name, mode)] = (status, secs)
            outputs[(name, mode)] = out
            if (k + 1) % 200 == 0:
                print("piglit_sweep: %d/%d runs, %.0f s" % (k + 1, len(futs), time.monotonic() - t0),
                      file=sys.stderr, flush=True)
    if args.out:
        os.makedirs(args.out, exist_ok=True)
        with open(os.path.join(args.out, "results.csv"), "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["test", "mode", "status", "seconds", "glshim_lit", "reason"])
            for (name, mode), (status, secs) in sorted(results.items()):
                out = outputs[(name, mode)]
                w.writerow([name, mode, status, "%.2f" % secs, "" if mode == "native" else vertices_lit(out),
                            "" if status == "pass" else reason(out)])
    print("piglit: %d tests, platform %s%s, %.0f s" % (len(names), args.platform,
                                                      ", GLSHIM_BACKEND=" + args.backend if args.backend else "",
                                                      time.monotonic() - t0))
    print("%-8s %6s %6s %6s %6s %6s %6s" % ("mode", *ORDER))
    for m in modes:
        counts = {s: 0 for s in ORDER}
        for n in names:
            counts[results[(n, m)][0]] += 1
        print("%-8s %6d %6d %6d %6d %6d %6d" % (m, *(counts[s] for s in ORDER)))
    allowed = {}
    if args.expect:
        with open(args.expect) as f:
            for line in f:
                line = line.split("#", 1)[0].strip()
                if line:
                    name, mode, status = line.rsplit(None, 2)
                    allowed[(name, mode)] = status
    regressions = []
    if "native" in modes:
        for n in names:
            if results[(n, "native")][0] != "pass":
                continue
            for m in modes:
                if m == "native":
                    continue
                st = results[(n, m)][0]
                if st != "pass" and allowed.get((n, m)) != st:
                    regressions.append((n, m, st, reason(outputs[(n, m)])))
        print("passing natively, not under glshim: %d" % len(regressions))
        for n, m, st, why in regressions:
            print("  %-60s %-8s %-7s %s" % (n, m, st, why))
        expected = [(n, m, st) for (n, m), st in sorted(allowed.items())
                    if (n, "native") in results and results[(n, "native")][0] == "pass" and (n, m) in results]
        if expected:
            print("passing natively, expected not to under glshim (tests/piglit/expected.txt says why): %d" % len(expected))
            for n, m, st in expected:
                print("  %-60s %-8s %-7s (got %s)" % (n, m, st, results[(n, m)][0]))
    # The lighting tests: glshim, not the driver, lit them (the vertices it lit, per mode).
    lighting = [n for n in names if re.search(args.lit_report, n)] if args.lit_report else []
    if lighting:
        glshim_modes = [m for m in modes if m != "native"]
        print("lighting tests (%s): status, and vertices glshim lit" % args.lit_report)
        for n in lighting:
            cells = ["%s %s" % (m, results[(n, m)][0]) if m == "native"
                     else "%s %s lit %d" % (m, results[(n, m)][0], vertices_lit(outputs[(n, m)]))
                     for m in ["native"] + glshim_modes if (n, m) in results]
            print("  %-60s %s" % (n, ", ".join(cells)))
    return 1 if regressions else 0


if __name__ == "__main__":
    sys.exit(main())
