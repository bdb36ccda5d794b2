#!/usr/bin/env python3
"""Real GL programs from Debian, natively and under glshim: the same frame compared.

Each program of the list (tests/programs/programs.txt) runs under Xvfb with the frame grabber
(frame_grab.so: a virtual clock, a fixed pid, and the N-th swap read back) once per mode:
  native   Mesa alone
  again    Mesa alone once more: what differs between two native runs is the program's own
           nondeterminism (random particles, threads), the floor for the comparisons below
  preload  LD_PRELOAD=libglshim.so after the grabber
  dropin   LD_LIBRARY_PATH=<build>/lib/dropin (the program "relinked" against glshim)
The frames of the glshim modes are compared with the native one pixel by pixel; the table gives
the exit status, the pixels that differ by more than 1/255 and by more than 8/255 in any channel,
the largest difference, and what GLSHIM_STATS reports (vertices glshim lit, its batches, the
origin of the context). Side-by-side images (native | glshim | difference x4) go to --out.

usage: programs.py --build build [--list FILE] [--modes native,again,preload,dropin] [--out DIR]
                   [--filter REGEX] [--timeout S]
The exit status is 1 when a program that gives a frame natively does not give one under glshim.
"""
import argparse
import os
import re
import shlex
import subprocess
import sys
import tempfile
import zlib
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def read_list(path):
    """name -> (frame number, argv) from 'name frame command args...' lines."""
    progs = []
    for line in open(path):
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        name, frame, *argv = shlex.split(line)
        progs.append((name, int(frame), argv))
    return progs


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    magic, dims, maxval, pixels = data.split(b"\n", 3)
    if magic != b"P6" or maxval != b"255":
        raise ValueError(path + ": not an 8-bit PPM")
    w, h = map(int, dims.split())
    return w, h, pixels[: w * h * 3]


def write_png(path, w, h, rgb):
    def chunk(kind, body):
        c = struct.pack(">I", len(body)) + kind + body
        return c + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    raw = b"".join(b"\0" + rgb[y * w * 3:(y + 1) * w * 3] for y in range(h))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 6)))
        f.write(chunk(b"IEND", b""))


def compare(a, b):
    """(pixels differing by > 1, by > 8, largest difference, amplified difference image)."""
    over1 = over8 = largest = 0
    diff = bytearray(len(a))
    for i in range(0, len(a), 3):
        d = max(abs(a[i] - b[i]), abs(a[i + 1] - b[i + 1]), abs(a[i + 2] - b[i + 2]))
        if d > 1:
            over1 += 1
        if d > 8:
            over8 += 1
        if d > largest:
            largest = d
        v = min(255, d * 4)
        diff[i] = diff[i + 1] = diff[i + 2] = v
    return over1, over8, largest, bytes(diff)


def side_by_side(w, h, images):
    rows = []
    for y in range(h):
        rows.append(b"".join(img[y * w * 3:(y + 1) * w * 3] for img in images))
    return len(images) * w, h, b"".join(rows)


def run(argv, mode, frame, out_ppm, build, timeout, home):
    env = dict(os.environ)
    grab = os.path.join(build, "tests", "programs", "frame_grab.so")
    lib = os.path.join(build, "lib", "libglshim.so")
    env.update(FRAME_GRAB_AT=str(frame), FRAME_GRAB_OUT=out_ppm, HOME=home,
               SDL_AUDIODRIVER="dummy", ALSOFT_DRIVERS="null", AUDIODEV="null")
    env.setdefault("USER", "glshim")  # foobillardplus copies $USER unchecked
    env.setdefault("LOGNAME", env["USER"])
    env.pop("GLSHIM_STATS", None)
    if mode in ("native", "again"):
        env["LD_PRELOAD"] = grab
    elif mode == "preload":
        env["LD_PRELOAD"] = grab + " " + lib
        env["GLSHIM_STATS"] = "1"
    elif mode == "dropin":
        env["LD_PRELOAD"] = grab
        env["LD_LIBRARY_PATH"] = os.path.join(build, "lib", "dropin") + (
            ":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
        env["GLSHIM_STATS"] = "1"
    if os.path.exists(out_ppm):
        os.unlink(out_ppm)
    try:
        p = subprocess.run(argv, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           timeout=timeout, stdin=subprocess.DEVNULL)
        status, text = p.returncode, p.stdout.decode("utf-8", "replace")
    except subprocess.TimeoutExpired as e:
        status, text = "timeout", (e.stdout or b"").decode("utf-8", "replace")
    stats = [l for l in text.splitlines() if l.startswith("glshim stats:")]
    return status, os.path.exists(out_ppm), stats, text


def stats_summary(lines):
    """Summed vertices_lit and batches, and the distinct origins, over a run's contexts."""
    lit = batches = 0
    origins = []
    for l in lines:
        m = re.search(r"vertices_lit (\d+) batches (\d+)", l)
        if m:
            lit += int(m.group(1))
            batches += int(m.group(2))
        o = re.search(r"origin (\w+)", l)
        if o and o.group(1) not in origins:
            origins.append(o.group(1))
    return lit, batches, "+".join(origins) or "-"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", required=True)
    ap.add_argument("--list", default=os.path.join(HERE, "programs.txt"))
    ap.add_argument("--modes", default="native,again,preload,dropin")
    ap.add_argument("--out", default="out/programs")
    ap.add_argument("--filter")
    ap.add_argument("--timeout", type=float, default=120)
    args = ap.parse_args()
    modes = args.modes.split(",")
    if modes[0] != "native":
        modes.insert(0, "native")
    os.makedirs(args.out, exist_ok=True)
    progs = read_list(args.list)
    if args.filter:
        progs = [p for p in progs if re.search(args.filter, p[0])]
    failures = []
    header = f"{'program':<16} {'mode':<8} {'status':<8} {'px>1':>7} {'px>8':>7} {'max':>4} {'of':>7} " \
             f"{'glshim lit':>11} {'batches':>9} origin"
    table = [header]
    print(header, flush=True)
    home = tempfile.mkdtemp(prefix="glshim-programs-")
    for name, frame, argv in progs:
        if not os.path.exists(argv[0]):
            line = f"{name:<16} {'-':<8} {'missing':<8} ({argv[0]} not installed)"
            table.append(line)
            print(line, flush=True)
            continue
        frames = {}
        for mode in modes:
            ppm = os.path.join(args.out, f"{name}.{mode}.ppm")
            status, got, stats, text = run(argv, mode, frame, ppm, args.build, args.timeout, home)
            with open(os.path.join(args.out, f"{name}.{mode}.log"), "w") as f:
                f.write(text)
            cells = ["", "", "", ""]
            if got:
                frames[mode] = read_ppm(ppm)
                if mode != "native" and "native" in frames:
                    w, h, a = frames["native"]
                    w2, h2, b = frames[mode]
                    if (w, h) == (w2, h2):
                        over1, over8, largest, diff = compare(a, b)
                        cells = [str(over1), str(over8), str(largest), str(w * h)]
                        sw, sh, img = side_by_side(w, h, [a, b, diff])
                        write_png(os.path.join(args.out, f"{name}.{mode}.png"), sw, sh, img)
                    else:
                        cells = ["size", f"{w2}x{h2}", "", f"{w * h}"]
                os.unlink(ppm)
            elif mode not in ("native", "again") and "native" in frames:
                failures.append(f"{name} ({mode}: status {status}, no frame)")
            glshim = mode not in ("native", "again")
            lit, batches, origin = stats_summary(stats) if glshim else (0, 0, "")
            shown = "frame" if got else str(status)
            line = (f"{name:<16} {mode:<8} {shown:<8} {cells[0]:>7} {cells[1]:>7} {cells[2]:>4} {cells[3]:>7} "
                    + (f"{lit:>11} {batches:>9} {origin}" if glshim else ""))
            table.append(line.rstrip())
            print(line.rstrip(), flush=True)
    with open(os.path.join(args.out, "summary.txt"), "w") as f:
        f.write("\n".join(table) + "\n")
    if failures:
        print("no frame under glshim where the native run gives one: " + ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
