#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
"""The onset of motion of the singleGrain tutorial's loose grain, against the
critical friction velocity of physics.md's rolling limit (paper eq. 1 with
Ling's laminar laws, eq. 2/3 corrected): for a sphere of d = 0.2 mm,
s = 2.65, nu = 1e-6 m^2/s, g = 9.81 m/s^2,
    theta_cr = (pi/6) / ((3/2) pi tan 60 + Re*/2),  Re* = u* d/nu,
solved for u*_cr (0.013359 m/s, Re* = 2.67, laminar).
'Onset': the first fluid step at which the grain is displaced by more than
1 % of d (elastic settling under the load is 3e-4 d); its u* is the mapped
bed shear (uniform over the bed in Couette flow), from
postProcessing/ddaCoupling/0/coupling.dat.
    onset.py [CASE]     prints the onset and u*/u*_cr (the Allrun calls it)
tests/singleGrain/check.py imports it."""
import math
import os
import sys

D, S, G, NU = 2e-4, 2.65, 9.81, 1e-6
MOVED = 0.01   # displacement of the onset [d]


def critical_ustar(d=D, s=S, g=G, nu=NU):
    """u*_cr [m/s] of the rolling limit (bisection on the Shields balance)."""
    def residual(u):
        return u * u / ((s - 1) * g * d) - (math.pi / 6) / (1.5 * math.pi * math.tan(math.pi / 3) + 0.5 * u * d / nu)
    lo, hi = 1e-6, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (lo, mid) if residual(mid) > 0 else (mid, hi)
    return 0.5 * (lo + hi)


def coupling_rows(case):
    """coupling.dat: time substeps exposed loaded meanShear maxShear maxUStar maxDisplacement ..."""
    path = os.path.join(case, "postProcessing", "ddaCoupling", "0", "coupling.dat")
    return [[float(v) for v in l.split()] for l in open(path) if not l.startswith("#")]


def onset(rows, d=D):
    """The first row in which the grain has moved by more than MOVED d, or None."""
    return next((r for r in rows if r[7] > MOVED * d), None)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    uCr = critical_ustar()
    if not os.path.isfile(os.path.join(case, "postProcessing", "ddaCoupling", "0", "coupling.dat")):
        print("no postProcessing/ddaCoupling/0/coupling.dat (coupling off?): no onset to find")
        return
    rows = coupling_rows(case)
    start = onset(rows)
    print(f"u*_cr = {uCr:.6g} m/s (Re* = {uCr * D / NU:.3g}, theta_cr = {uCr**2 / ((S - 1) * G * D):.4f})")
    if start is None:
        print(f"no onset: the grain moved less than {MOVED} d up to t = {rows[-1][0]:g} s, "
              f"u* = {rows[-1][6]:.6g} m/s = {rows[-1][6] / uCr:.4f} u*_cr")
    else:
        print(f"onset at t = {start[0]:g} s: u* = {start[6]:.6g} m/s, u*/u*_cr = {start[6] / uCr:.4f}")


if __name__ == "__main__":
    main()
