#!/usr/bin/env python3
"""Shields diagram of angular grains from angularShieldsCurve's tables.

    plotAngularShields.py [out.png] [angularShields.dat ...]

Defaults: postProcessing/angularShields/0/angularShields.dat (mu of the case)
and frictionStudy/postProcessing/angularShields/0/angularShields.dat (mu 1,
when present) next to this script; angularShields.png beside the first.
Draws on log-log (Re*, theta) axes each shape's DDA thresholds (bracket as
error bars), the disc's curve (Ling's rolling limit, compacity angle 60 deg,
physics.md "Single grain on a bed": the DDA's disc thresholds of shieldsCurve
lie on it to 0.04 %, docs/singleGrain.md) and the Paphitis (2001) mean curve
(physics.md "Experimental Shields curve"). Needs matplotlib; no display.
"""
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
dats = sys.argv[2:] or [p for p in (
    os.path.join(here, "postProcessing", "angularShields", "0", "angularShields.dat"),
    os.path.join(here, "frictionStudy", "postProcessing", "angularShields", "0", "angularShields.dat"))
    if os.path.isfile(p)]
png = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(dats[0]), "angularShields.png")


def readTable(path):
    with open(path) as f:
        lines = [l.split() for l in f if l.strip()]
    comments = [l for l in lines if l[0] == "#"]
    header = comments[0][1:]
    words = comments[1][2:]
    settings = dict(zip(words[0::2], words[1::2]))
    rows = [dict(zip(header, l)) for l in lines if l[0] != "#"]
    return rows, settings


def discRolling(Re, laminarLimit=30.0, CL=1.0):
    """Ling's rolling limit of a sphere at Re* (physics.md), theta_c = 60 deg."""
    t = math.tan(math.pi/3)
    if Re < laminarLimit:
        fd, fl = 1.5*math.pi, 0.5*Re*CL
    else:
        a = 2.5*math.log(15.0)          # V_f/u*
        Rep = a*Re
        Cd = 0.44 if Rep > 1000 else 24.0/Rep*(1 + 0.15*Rep**0.687)
        fd = math.pi/8*Cd*a*a
        fl = CL*a*math.sqrt(5.0/Re)
    return (math.pi/6)/(fl + fd*t)


def paphitis(Re):
    return 0.188/(1 + Re) + 0.0475*(1 - 0.699*math.exp(-0.015*Re))


fig, ax = plt.subplots(figsize=(8, 5.5))
Re = [10**(-2 + 6*i/400) for i in range(401)]
ax.plot([r for r in Re if r < 30], [discRolling(r) for r in Re if r < 30], "k-", lw=1.5,
        label="disc: Ling's rolling limit, 60° (= DDA disc curve, shieldsCurve)")
ax.plot([r for r in Re if r >= 30], [discRolling(r) for r in Re if r >= 30], "k-", lw=1.5)
ax.plot(Re, [paphitis(r) for r in Re], "k--", lw=1.2, label="Paphitis (2001), experimental mean")
markers = {"square": "s", "hexagon": "h", "rectangle2": "D"}
colours = {"square": "C0", "hexagon": "C2", "rectangle2": "C3"}
for k, dat in enumerate(dats):
    rows, settings = readTable(dat)
    mu = settings.get("mu", "?")
    for shape in dict.fromkeys(r["shape"] for r in rows):
        sel = [r for r in rows if r["shape"] == shape]
        x = [float(r["Re_star"]) for r in sel]
        y = [float(r["theta"]) for r in sel]
        lo = [float(r["theta"]) - float(r["theta_lo"]) for r in sel]
        hi = [float(r["theta_hi"]) - float(r["theta"]) for r in sel]
        modes = sorted(set(r["mode"] for r in sel))
        ax.errorbar(x, y, yerr=[lo, hi], marker=markers.get(shape, "o"),
                    color=colours.get(shape, "C%d" % (4 + k)), ls="-" if k == 0 else ":",
                    mfc="none" if k else None, ms=5, lw=1,
                    label=f"DDA {shape}, mu {mu} ({'/'.join(modes)})")
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlim(1e-2, 1e4)
ax.set_ylim(0.015, 0.4)
ax.set_xlabel("Re* = u* d_eq / nu")
ax.set_ylabel("theta_cr = tau / ((rho_s - rho_f) g d_eq)")
ax.set_title("Single angular grain on two fixed discs (DDA, Ling's forces on d_eq)")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=7.5, loc="upper right")
fig.tight_layout()
fig.savefig(png, dpi=120)
print("wrote", png)
