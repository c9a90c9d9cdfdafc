#!/usr/bin/env python3
"""Checks of the singleGrain tutorial: the loose grain starts to move at the
critical friction velocity of physics.md's rolling limit (paper eq. 1 with
Ling's laminar laws, eq. 2/3 corrected): for a sphere of d = 0.2 mm,
s = 2.65, nu = 1e-6 m^2/s, g = 9.81 m/s^2,
    theta_cr = (pi/6) / ((3/2) pi tan 60 + Re*/2),  Re* = u* d/nu,
solved here for u*_cr (0.013359 m/s, Re* = 2.67, laminar).
'Starts to move': the first fluid step at which the grain is displaced by
more than 1 % of d (elastic settling under the load is 3e-4 d); its u* is
the mapped bed shear (uniform over the bed in Couette flow)."""
import math
import os
import sys

case = sys.argv[1]
d, s, g, nu = 2e-4, 2.65, 9.81, 1e-6
failed = 0


def check(name, ok, detail):
    global failed
    print(("PASS " if ok else "FAIL ") + name + ": " + detail)
    failed += 0 if ok else 1


def residual(u):
    return u * u / ((s - 1) * g * d) - (math.pi / 6) / (1.5 * math.pi * math.tan(math.pi / 3) + 0.5 * u * d / nu)


lo, hi = 1e-6, 1.0
for _ in range(200):
    mid = 0.5 * (lo + hi)
    lo, hi = (lo, mid) if residual(mid) > 0 else (mid, hi)
uCr = 0.5 * (lo + hi)

rows = [[float(v) for v in l.split()] for l in
        open(os.path.join(case, "postProcessing", "ddaCoupling", "0", "coupling.dat")) if not l.startswith("#")]
# columns: time substeps exposed loaded meanShear maxShear maxUStar maxDisplacement ...
uniform = max(abs(r[5] - r[4]) / r[4] for r in rows if r[0] > 0.2)
check("uniformBedShear", uniform < 1e-9, f"max (max - mean)/mean bed shear {uniform:.1e} once developed (t > 0.2 s)")
start = next((r for r in rows if r[7] > 0.01 * d), None)
if start is None:
    check("grainStarts", False, f"no motion up to u* = {rows[-1][6]:.6g} ({rows[-1][6] / uCr:.4f} u*_cr)")
else:
    ratio = start[6] / uCr
    check("grainStartsAtCriticalUStar", abs(ratio - 1) < 0.02,
          f"starts at t = {start[0]:g} s, u* = {start[6]:.6g} m/s = {ratio:.4f} u*_cr "
          f"(u*_cr = {uCr:.6g}, Re* = {uCr * d / nu:.3g}, theta_cr = {uCr**2 / ((s - 1) * g * d):.4f})")
    below = [r for r in rows if r[6] < 0.98 * uCr and r[0] > 0.05]
    hold = max(r[7] for r in below) / d if below else float("nan")
    check("grainHoldsBelow", below and hold < 0.01,
          f"largest displacement {hold:.2e} d over {len(below)} steps with u* < 0.98 u*_cr")
    dev = next(r for r in rows if r[0] > 0.2)
    check("rampCrossesThreshold", dev[6] < 0.98 * uCr and rows[-1][6] > 1.02 * uCr,
          f"u* from {dev[6] / uCr:.3f} (t = {dev[0]:g} s) to {rows[-1][6] / uCr:.3f} u*_cr")
sys.exit(1 if failed else 0)
