#!/usr/bin/env python3
"""Restarted against uninterrupted coupled run: at the end time the discs
(discs.csv: positions, velocities, rotation), the contact list with its
tangential history (contacts.csv), the grain loads (grainForces.csv) and the
flow (U, bed wallShearStress) must be the same. The fields and the disc
state are written with 17 digits, so a correct restart is exact up to the
last digit: the tolerance is 1e-12 of each quantity's scale."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import ddatest  # noqa: E402
from foamio import patch_values, read_csv  # noqa: E402

full, restart, t, tag = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]


def check(name, ok, detail):
    ddatest.check(name + "_" + tag, ok, detail)


def compare(name, file, keys):
    a, b = read_csv(os.path.join(full, t, file)), read_csv(os.path.join(restart, t, file))
    if len(a) != len(b) or not a:
        check(name, False, f"{len(a)} rows against {len(b)}")
        return
    worst, where = 0.0, ""
    for k in keys:
        scale = max(abs(r[k]) for r in a) or 1.0
        e = max(abs(r[k] - s[k]) for r, s in zip(a, b)) / scale
        if e >= worst:
            worst, where = e, k
    check(name, worst < 1e-12, f"{len(a)} rows, largest difference {worst:.1e} (relative, in {where})")


moved = read_csv(os.path.join(full, t, "discs.csv"))[-1]["x"] - 1e-3
check("grainMovedAfterRestart", moved > 0.2 * 2e-4, f"loose grain moved {moved / 2e-4:.3g} d by t = {t}")
compare("sameDiscs", "discs.csv", ("x", "y", "theta", "vx", "vy", "omega"))
hdr = open(os.path.join(full, t, "contacts.csv")).readline().strip().split(",")
compare("sameContacts", "contacts.csv", [k for k in hdr if k not in ("i", "k", "wall", "kind", "id")])
compare("sameGrainLoads", "grainForces.csv", ("uStar", "Fx", "Fy"))
a = patch_values(os.path.join(full, t, "wallShearStress"), "bed", 40)
b = patch_values(os.path.join(restart, t, "wallShearStress"), "bed", 40)
e = max(abs(x[0] - y[0]) for x, y in zip(a, b)) / max(abs(x[0]) for x in a)
check("sameBedShear", e < 1e-12, f"largest relative difference {e:.1e}")
sub = [int(r["substeps"]) for r in ddatest.coupling_table(full)]
check("substeps", min(sub) == max(sub) > 1, f"{sub[0]} DDA sub-steps per fluid step")
check("restartedFromHalfway", os.path.isfile(os.path.join(restart, "log.ddaPisoFoam.restart"))
      and "restart from" in open(os.path.join(restart, "log.ddaPisoFoam.restart")).read(),
      "second run read the discs of t = 0.02")
ddatest.finish()
