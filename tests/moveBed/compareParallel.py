#!/usr/bin/env python3
"""moveBed, serial against 2 ranks (uniform diffusivity): the discs and the
moved mesh (reconstructed points, matched by their sorted coordinates) agree
to the convergence of the linear solvers, which differ between the serial
and the decomposed cellDisplacement and pressure solves (measured: mesh
points 1e-8 of their motion, discs 4e-9 d; bounds 1e-6 and 1e-7 d). With
'quadratic inverseDistance (bed)' the two differ by 2e-3 d: that
diffusivity is not used in parallel here (docs/coupling.md)."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import read_csv  # noqa: E402

serial, parallel, t = sys.argv[1], sys.argv[2], sys.argv[3]


def points(path):
    text = open(path).read()
    body = text[text.index("(", text.index("}")) + 1:]
    return sorted(tuple(float(v) for v in m.split()) for m in re.findall(r"\(([^()]*)\)", body))


a, b = read_csv(os.path.join(serial, t, "discs.csv")), read_csv(os.path.join(parallel, t, "discs.csv"))
e = max(max(abs(x[k] - y[k]) for k in ("x", "y")) for x, y in zip(a, b)) / 2e-4
pa, pb = points(os.path.join(serial, t, "polyMesh", "points")), points(os.path.join(parallel, t, "polyMesh", "points"))
p0 = points(os.path.join(serial, "constant", "polyMesh", "points"))
ep = max(abs(x[1] - y[1]) for x, y in zip(pa, pb))
moved = max(abs(x[1] - y[1]) for x, y in zip(pa, p0))
ok = len(a) == len(b) == 11 and e < 1e-7 and len(pa) == len(pb) and ep < 1e-6 * moved and moved > 0
print(("PASS " if ok else "FAIL ") + f"parallelMoveBed: discs differ by {e:.1e} d, mesh points by {ep:.1e} m "
      f"(mesh moved up to {moved:.2e} m)")
sys.exit(0 if ok else 1)
