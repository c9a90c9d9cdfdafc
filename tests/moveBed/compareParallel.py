#!/usr/bin/env python3
"""moveBed, serial against 2 ranks (diffusivity quadratic inverseFaceDistance
(bed), p and cellDisplacement solved to their tolerances): the discs and the
moved mesh (reconstructed points, matched by their sorted coordinates) agree
to round-off.

What round-off means here: the grain rolls from 0.025 s and the contacts
amplify any difference about 1e3-fold by 0.035 s. The serial case run on a
renumbered mesh (renumberMesh: only the order of the sums changes) ends
1.3e-12 d from the plain serial run; 2 ranks end 6.6e-13 d from it, mesh
points 1.3e-15 m of a 1.2e-4 m motion (1e-11, the 1e-13 tolerance of the
cellDisplacement solve), velocities 7e-13 of the largest. Bounds: 1e-10 d,
1e-9 of the motion, 1e-9 of the largest speed. What they catch (measured,
docs/coupling.md): 'inverseDistance' (not converged, 1.7e-5 d at 0.03 s),
FaceCellWave's 1 % propagation tolerance (2.5e-6 d, 1.8e-4 of the motion),
p with relTol 0.01 (3.5e-6 d)."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import read_csv  # noqa: E402
from ddatest import check, finish  # noqa: E402

serial, parallel, t = sys.argv[1], sys.argv[2], sys.argv[3]


def points(path):
    text = open(path).read()
    body = text[text.index("(", text.index("}")) + 1:]
    return sorted(tuple(float(v) for v in m.split()) for m in re.findall(r"\(([^()]*)\)", body))


a, b = read_csv(os.path.join(serial, t, "discs.csv")), read_csv(os.path.join(parallel, t, "discs.csv"))
e = max(max(abs(x[k] - y[k]) for k in ("x", "y")) for x, y in zip(a, b)) / 2e-4
speed = max(max(abs(x[k]) for k in ("vx", "vy")) for x in a)
ev = max(max(abs(x[k] - y[k]) for k in ("vx", "vy")) for x, y in zip(a, b)) / speed
pa, pb = points(os.path.join(serial, t, "polyMesh", "points")), points(os.path.join(parallel, t, "polyMesh", "points"))
p0 = points(os.path.join(serial, "constant", "polyMesh", "points"))
ep = max(max(abs(u - v) for u, v in zip(x, y)) for x, y in zip(pa, pb))
moved = max(abs(x[1] - y[1]) for x, y in zip(pa, p0))
ok = (len(a) == len(b) == 11 and e < 1e-10 and ev < 1e-9
      and len(pa) == len(pb) and moved > 0.25 * 2e-4 and ep < 1e-9 * moved)
check("parallelMoveBed", ok, f"at {t} s discs differ by {e:.1e} d, velocities by {ev:.1e} "
      f"of the largest, mesh points by {ep:.1e} m (mesh moved up to {moved:.2e} m)")
finish()
