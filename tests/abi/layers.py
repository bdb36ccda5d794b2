#!/usr/bin/env python3
"""The library's floors: which folder of libglshim/ may include which.

Each folder may include itself and the floors below it (FLOORS, bottom first). The build enforces
it for every source file (libglshim/CMakeLists.txt: one include directory per floor); this test
also covers headers that only upper floors include. An include that breaks the rule fails the
test unless it is one of KNOWN; an entry of KNOWN that no longer occurs fails it too.

  layers.py SOURCE_DIR          check (exit 1 on a new or a stale exception)
  layers.py SOURCE_DIR --table  print the folder-to-folder include counts as a Markdown table
"""
import collections
import pathlib
import re
import sys

# Bottom first: utilities, plain API state, derivation, the kernels, the backends, the assembly
# and draw paths that hand lit primitives to a backend, and the GL entry points on top.
FLOORS = ["support", "state", "validate", "kernels", "backends", "geometry", "api"]
# Libraries of their own: they include nothing of the floors.
OWN = ["glut"]

# (file, folder it includes): walls still to move. None are left; an entry here makes an
# exception, and it must name why.
KNOWN = set()

INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_0-9]+)/', re.M)


def edges(root):
    """(file relative to root, its folder, the folder it includes) for every quoted include."""
    folders = FLOORS + OWN
    for path in sorted(root.rglob("*")):
        if path.suffix not in (".cpp", ".hpp", ".h", ".c"):
            continue
        rel = path.relative_to(root).as_posix()
        top = rel.split("/", 1)[0]
        if top not in folders:
            continue
        for target in INCLUDE.findall(path.read_text(encoding="utf-8", errors="replace")):
            if target in folders:
                yield rel, top, target


def allowed(source, target):
    if source == target:
        return True
    if source in OWN or target in OWN:
        return False
    return FLOORS.index(target) < FLOORS.index(source)


def main(argv):
    if len(argv) < 2:
        print(__doc__, file=sys.stderr)
        return 2
    root = pathlib.Path(argv[1])
    found = list(edges(root))
    if not found:
        print(f"layers.py: no includes found under {root}", file=sys.stderr)
        return 1
    if "--table" in argv[2:]:
        counts = collections.Counter((s, t) for _, s, t in found)
        cols = FLOORS + OWN
        print("| includes → | " + " | ".join(cols) + " |")
        print("|---" * (len(cols) + 1) + "|")
        for s in cols:
            cells = []
            for t in cols:
                n = counts.get((s, t), 0)
                cells.append("" if n == 0 else (f"{n}" if allowed(s, t) else f"**{n}**"))
            print(f"| {s} | " + " | ".join(cells) + " |")
        return 0
    broken = {(f, t) for f, s, t in found if not allowed(s, t)}
    new = sorted(broken - KNOWN)
    stale = sorted(KNOWN - broken)
    for f, t in new:
        print(f"layers.py: {f} includes {t}/, a floor above it (order: {' < '.join(FLOORS)})")
    for f, t in stale:
        print(f"layers.py: {f} no longer includes {t}/: remove it from KNOWN")
    print(f"layers.py: {len(found)} includes between folders, {len(broken)} across the floors "
          f"({len(KNOWN)} known), {len(new)} new, {len(stale)} stale")
    return 1 if new or stale else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
