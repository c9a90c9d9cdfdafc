#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
# Runs under $DDAFOAM_PYTHON (etc/bashrc: a python3 with numpy and matplotlib), not
# whichever python3 comes first on PATH.
"""The coupled solver's bed shear over the heaps of cfd/alpha<A> (Allrun).

For every cfd/alpha<A>/<time>/bedShear.csv (ddaPisoFoam: x,y,z,tauX,tauY,tauZ,
area of every bed face) the profile landformShields uses
(src/dda/include/dda/WallShearProfile.hpp):
    f = sign(-tauX) sqrt(|tau|)/u*_ref,  u*_ref from the faces with
    lo <= x/d <= hi (area-weighted mean |tau|),
against x/d from the crest (x = 0). Writes cfd/bedShear.png and prints, per
angle: u*_ref, the largest f and where, the extent of f < 0 (flow running
upstream at the bed: the lee recirculation) and f at the upstream toe.

Usage: plotBedShear.py CFD_DIR TIME LO HI [D]   (D the grain size, 1e-3 m)
"""
import csv
import glob
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def profile(path, d, lo, hi):
    faces = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(path, newline=""))]
    mag = lambda f: math.sqrt(f["tauX"]**2 + f["tauY"]**2 + f["tauZ"]**2)
    ref = [f for f in faces if lo <= f["x"]/d <= hi]
    if not ref:
        sys.exit(f"plotBedShear: no face of {path} in the window ({lo} {hi}) d")
    u_ref = math.sqrt(sum(f["area"]*mag(f) for f in ref)/sum(f["area"] for f in ref))
    faces.sort(key=lambda f: f["x"])
    xi = [f["x"]/d for f in faces]
    fac = [(-1 if f["tauX"] > 0 else 1)*math.sqrt(mag(f))/u_ref for f in faces]
    return u_ref, xi, fac


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__)
    cfd, time, lo, hi = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    d = float(sys.argv[5]) if len(sys.argv) > 5 else 1e-3
    cases = sorted(glob.glob(os.path.join(cfd, "alpha*")), key=lambda c: float(c.split("alpha")[-1]))
    fig, ax = plt.subplots(figsize=(10, 4.5))
    print("# alpha u*_ref[m/s] f_max x_max[d] f_toe(-30.5d) reversed_from[d] reversed_to[d] f_min")
    for c in cases:
        path = os.path.join(c, time, "bedShear.csv")
        if not os.path.exists(path):
            print("missing", path)
            continue
        a = float(c.split("alpha")[-1])
        u_ref, xi, fac = profile(path, d, lo, hi)
        k = max(range(len(fac)), key=lambda i: fac[i])
        toe = min(range(len(xi)), key=lambda i: abs(xi[i] + 30.5))
        rev = [x for x, f in zip(xi, fac) if f < 0 and -31 < x < 120]
        print("%g %.5g %.4f %.2f %.4f %s %s %.4f" % (a, u_ref, fac[k], xi[k], fac[toe],
              "%.1f" % min(rev) if rev else "-", "%.1f" % max(rev) if rev else "-", min(fac)))
        ax.plot(xi, fac, lw=1.2, label="alpha = %g deg (u*_ref = %.4f m/s)" % (a, u_ref))
    ax.axhline(0, color="k", lw=0.6)
    ax.axhline(1, color="k", lw=0.6, ls=":")
    ax.axvspan(lo, hi, color="0.85", label="reference window")
    ax.axvline(-30.5, color="0.5", lw=0.6, ls="--")
    ax.axvline(30.5, color="0.5", lw=0.6, ls="--")
    ax.set_xlabel("x/d from the crest (flow from left to right; toes at -30.5 and 30.5)")
    ax.set_ylabel("u*/u*_ref (signed: < 0 flow upstream)")
    ax.set_title("Bed shear of ddaPisoFoam (kOmegaSST) over heaps of 61 base grains, d = %g m" % d)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(cfd, "bedShear.png"), dpi=130)


if __name__ == "__main__":
    main()
