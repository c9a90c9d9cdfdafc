#!/usr/bin/env python3
"""moveBed, restarted against uninterrupted: discs and mesh points at the end
are the same to the last digit (fields, points and discs are written with 17
digits)."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import read_csv  # noqa: E402
from ddatest import check, finish  # noqa: E402

full, restart, t = sys.argv[1], sys.argv[2], sys.argv[3]


def points(path):
    text = open(path).read()
    body = text[text.index("(", text.index("}")) + 1:]
    return [tuple(float(v) for v in m.split()) for m in re.findall(r"\(([^()]*)\)", body)]


a, b = read_csv(os.path.join(full, t, "discs.csv")), read_csv(os.path.join(restart, t, "discs.csv"))
e = max(max(abs(x[k] - y[k]) for k in ("x", "y", "vx", "vy", "omega")) for x, y in zip(a, b))
pa, pb = points(os.path.join(full, t, "polyMesh", "points")), points(os.path.join(restart, t, "polyMesh", "points"))
ep = max(max(abs(u - v) for u, v in zip(x, y)) for x, y in zip(pa, pb))
restarted = "restart from" in open(os.path.join(restart, "log.restart")).read()
ok = restarted and len(a) == len(b) and e < 1e-15 and len(pa) == len(pb) and ep < 1e-18
check("restartMoveBed", ok, f"stopped at 0.02 s and continued: discs differ by {e:.1e}, "
      f"mesh points by {ep:.1e} m")
finish()
