#!/usr/bin/env python3
"""moveBed checks: the bed patch (the points at y = 0 of constant/polyMesh)
at time t was moved, at the start of that step, by the mean over a window
of one grain diameter (16 samples) of H_prev(s) - H_ref(s): the envelope of
the discs of the previous step against that of constant/discs.csv
(bedMotion.H). Recomputed here by brute force over the discs.
    check.py CASE T_PREV T [MAX_BED_STEP]
With MAX_BED_STEP (coupling { maxBedStep; }): the bed point moved from where
it was at T_PREV toward that target by at most MAX_BED_STEP."""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import read_csv  # noqa: E402
from ddatest import check, finish  # noqa: E402

case, tPrev, t = sys.argv[1], sys.argv[2], sys.argv[3]
maxStep = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0


def points(path):
    text = open(path).read()
    body = text[text.index("(", text.index("}")) + 1:]
    return [tuple(float(v) for v in m.split()) for m in re.findall(r"\(([^()]*)\)", body)]


def envelope(discs):
    def H(s):
        best = -math.inf
        for d in discs:
            r = 0.5 * d["d"]
            q = r * r - (s - d["x"]) ** 2
            if q > 0:
                best = max(best, d["y"] + math.sqrt(q))
        return best
    return H


p0 = points(os.path.join(case, "constant", "polyMesh", "points"))
p1 = points(os.path.join(case, t, "polyMesh", "points"))
pPrev = points(os.path.join(case, tPrev, "polyMesh", "points")) if maxStep > 0 else p0
ref = envelope(read_csv(os.path.join(case, "constant", "discs.csv")))
now = envelope(read_csv(os.path.join(case, tPrev, "discs.csv")))
w, m = 2e-4, 16
bed = [i for i, p in enumerate(p0) if p[1] == 0.0]
err = errX = largest = lag = stepMax = 0.0
for i in bed:
    s = p0[i][0]
    acc = 0.0
    for k in range(m):
        sk = s + w * ((k + 0.5) / m - 0.5)
        a, b = now(sk), ref(sk)
        if math.isfinite(a) and math.isfinite(b):
            acc += a - b
    dy = acc / m
    if maxStep > 0:
        before = pPrev[i][1] - p0[i][1]
        moved = min(max(dy - before, -maxStep), maxStep)
        lag = max(lag, abs(dy - before - moved))
        stepMax = max(stepMax, abs(p1[i][1] - pPrev[i][1]))
        dy = before + moved
    largest = max(largest, abs(dy))
    err = max(err, abs((p1[i][1] - p0[i][1]) - dy))
    errX = max(errX, abs(p1[i][0] - p0[i][0]))
if maxStep > 0:
    check("bedStepLimited", lag > 0 and stepMax <= maxStep * (1 + 1e-9),
          f"maxBedStep {maxStep:.3g} m: largest bed step {stepMax:.3g} m, the bed {lag:.3g} m behind the envelope")
check("bedMoved", largest > (0.05 if maxStep > 0 else 0.2) * 2e-4, f"largest bed displacement {largest:.3g} m ({largest / 2e-4:.2f} d), {len(bed)} bed points")
check("bedFollowsEnvelope", err < 1e-12 and errX < 1e-15,
      f"max |bed point displacement - smoothed envelope change| {err:.1e} m, along the bed {errX:.1e} m")
moved = sum(1 for a, b in zip(p0, p1) if abs(a[1] - b[1]) > 1e-9 and a[1] > 0 and a[1] < 5e-4)
check("interiorFollows", moved > len(bed), f"{moved} interior points moved by the motion solver")
log = open(os.path.join(case, "log.ddaPisoFoam")).read()
q = [(float(a), float(b)) for a, b in re.findall(r"smallest volume ratio ([0-9.e+-]+), largest non-orthogonality ([0-9.e+-]+)", log)]
cont = [abs(float(v)) for v in re.findall(r"global = ([0-9.e+-]+), cumulative", log)]
check("meshQuality", q and min(a for a, _ in q) > 0.1 and max(b for _, b in q) < 75,
      f"{len(q)} motions, smallest volume ratio {min(a for a, _ in q):.3f}, largest non-orthogonality {max(b for _, b in q):.1f} deg")
check("continuity", max(cont) < 1e-14, f"largest global continuity error per corrector {max(cont):.1e}")
finish()
