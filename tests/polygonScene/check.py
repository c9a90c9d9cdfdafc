#!/usr/bin/env python3
"""Checks of tests/polygonScene, from the <time>/polygons.csv files of
ddaSolver runs of tutorials/polygons/blockOnSlope.

  slope CASE ANGLE_DEG MU [frictionless]
      A square block on a floor under gravity (g sin a, -g cos a).
      tan a < mu: it stays: the displacement between t = 0.01 s and the end is
      below 1e-7 m. Sliding at the lowest slope tested (a = phi + 1 deg) would
      cover 0.5 * 0.19 * 0.05^2 = 2.4e-4 m in the same time, 2400 times more;
      the tangential springs' elastic deflection (m g sin a / (2 kt) = 4.5e-7 m)
      is set by 0.01 s and does not count.
      tan a > mu: it slides at g (sin a - mu cos a): quadratic least-squares fit
      of x(t) over the write times 0.01 ... 0.06 s; relative error < 1e-3. The
      start (the block is placed touching the floor, not at its static
      overlap) excites the contact springs; with the damping ratio 0.3 and
      omega = sqrt(2 kn/m) = 2.7e3 1/s they decay as exp(-0.3 omega t), to
      3e-4 of the start by 0.01 s. frictionless (mu 0, no damping):
      acceleration g sin a, the undamped bounce kept (3e-3).
  same A B
      Two runs' last polygons.csv (and polygonContacts.csv) agree: restart.
  budget CASE
      energyConsistent: the energy budget (kinetic + gravitational + elastic +
      dissipated - external work) closes to the Newton tolerance, from
      postProcessing/dda/0/summary.dat. Each step adds at most
      tol |v_n + v_n+1| (|M dv| + dt |F_w| + |M v_n|) to it
      (src/dda/tests/polygons/PolygonEnergyConsistentTest.cpp); for the block,
      |v_n + v_n+1| |M v_n| <= 4 K and dt |F_w| |v_n + v_n+1| <= 2 m g v dt
      (< 4 K for the step and speeds here), so the relative drift (against the
      largest kinetic + elastic energy) stays below 10 tol per step:
      10 tol N, with tol = 1e-10 (the default; the case sets none).
"""
import glob
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, finish, read_table  # noqa: E402

G = 9.81


def series(case):
    """(t, x, y, theta) at every write time of case with a polygons.csv."""
    rows = []
    for d in glob.glob(os.path.join(case, "[0-9]*")):
        f = os.path.join(d, "polygons.csv")
        if not os.path.isfile(f):
            continue
        a = np.genfromtxt(f, delimiter=",", names=True, dtype=None, encoding=None)
        rows.append((float(os.path.basename(d)), float(a["x"]), float(a["y"]), float(a["theta"])))
    rows.sort()
    return np.array(rows)


def slope(case, angle, mu, frictionless):
    a = math.radians(angle)
    s = series(case)
    s = s[s[:, 0] >= 0.01 - 1e-12]
    if len(s) < 5:
        return check(f"slope[{angle:g} deg]", False, f"only {len(s)} write times in {case}")
    t, x = s[:, 0], s[:, 1]
    if frictionless:
        expected = G*math.sin(a)
        tol = 3e-3
    elif math.tan(a) < mu:
        disp = abs(x[-1] - x[0])
        ok = disp < 1e-7
        return check(f"stays[a {angle:g} deg, tan a {math.tan(a):.4f} < mu {mu}]", ok,
                     f"displacement {disp:.2e} m over {t[-1] - t[0]:.3f} s (limit 1e-7 m),"
                     f" rotation {abs(s[-1, 3] - s[0, 3]):.1e} rad")
    else:
        expected = G*(math.sin(a) - mu*math.cos(a))
        tol = 1e-3
    c = np.polyfit(t, x, 2)
    acc = 2*c[0]
    err = acc/expected - 1
    ok = abs(err) < tol and abs(s[-1, 3] - s[0, 3]) < 1e-3
    what = "slidesFrictionless" if frictionless else f"slides[tan a {math.tan(a):.4f} > mu {mu}]"
    law = "g sin a" if frictionless else "g (sin a - mu cos a)"
    return check(f"{what}[a {angle:g} deg]", ok,
                 f"acceleration {acc:.6f} m/s^2,"
                 f" {law} = {expected:.6f}, relative error {err:.1e} (limit {tol:g}),"
                 f" rotation {abs(s[-1, 3] - s[0, 3]):.1e} rad")


def same(name, a, b):
    def last(case):
        ts = sorted((float(os.path.basename(d)), d) for d in glob.glob(os.path.join(case, "[0-9]*"))
                    if os.path.isfile(os.path.join(d, "polygons.csv")))
        return ts[-1]
    (ta, da), (tb, db) = last(a), last(b)
    if ta != tb:
        return check(f"restart[{name}]", False, f"last times {ta} and {tb}")
    worst, identical = 0.0, True
    for f in ("polygons.csv", "polygonContacts.csv"):
        A, B = open(os.path.join(da, f)).read(), open(os.path.join(db, f)).read()
        identical = identical and A == B
        la = [l.split(",") for l in A.splitlines()[1:]]
        lb = [l.split(",") for l in B.splitlines()[1:]]
        if len(la) != len(lb):
            return check(f"restart[{name}]", False, f"{f}: {len(la)} against {len(lb)} rows")
        for ra, rb in zip(la, lb):
            for u, v in zip(ra, rb):
                try:
                    fu, fv = float(u), float(v)
                except ValueError:
                    continue
                worst = max(worst, abs(fu - fv)/max(abs(fu), abs(fv), 1e-300))
    sa = series(a)
    moved = abs(sa[-1, 1] - sa[0, 1])
    ok = worst <= 1e-12 and moved > 1e-6
    return check(f"restart[{name}]", ok,
                 f"at t = {ta:g}, polygons.csv and"
                 f" polygonContacts.csv {'bit-identical' if identical else 'differ'}; largest relative"
                 f" difference {worst:.1e} (limit 1e-12); the block moved {moved:.2e} m")


def budget(case):
    f = os.path.join(case, "postProcessing", "dda", "0", "summary.dat")
    row = read_table(f)[0]
    integrator, steps, drift = row["integrator"], int(row["steps"]), row["relativeEnergyDrift"]
    limit = 10*1e-10*steps
    ok = integrator == "energyConsistent" and abs(drift) < limit
    return check(f"budget[{os.path.basename(case)}]", ok,
                 f"{integrator}, {steps} steps,"
                 f" relative energy drift {drift:.1e} (limit 10 tol N = {limit:.1e})")


if __name__ == "__main__":
    cmd = sys.argv[1]
    if cmd == "budget":
        budget(sys.argv[2])
    elif cmd == "slope":
        slope(sys.argv[2], float(sys.argv[3]), float(sys.argv[4]),
                   len(sys.argv) > 5 and sys.argv[5] == "frictionless")
    else:
        same(sys.argv[2], sys.argv[3], sys.argv[4])
    finish()
