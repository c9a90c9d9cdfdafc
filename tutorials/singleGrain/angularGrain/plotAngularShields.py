#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
# Runs under $DDAFOAM_PYTHON (etc/bashrc: a python3 with numpy and matplotlib), not
# whichever python3 comes first on PATH.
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

# tutorials/common (the checkout's, also for a copy of the case elsewhere)
sys.path.insert(0, os.path.join(os.environ.get("DDAFOAM_PROJECT_DIR", os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")), "tutorials", "common"))
from shields import paphitis, read_columns  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
dats = sys.argv[2:] or [p for p in (
    os.path.join(here, "postProcessing", "angularShields", "0", "angularShields.dat"),
    os.path.join(here, "frictionStudy", "postProcessing", "angularShields", "0", "angularShields.dat"))
    if os.path.isfile(p)]
png = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(dats[0]), "angularShields.png")


def readTable(path):
    """(rows as dicts by column name, settings)"""
    columns, settings = read_columns(path)
    n = len(next(iter(columns.values())))
    return [{k: v[i] for k, v in columns.items()} for i in range(n)], settings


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


# Top: the diagram. Bottom: each threshold over the disc's at the same Re*
# (ratio_disc), the shapes set side by side (Re* times 0.87, 1, 1.15) so that
# thresholds that coincide (the square and the rectangle at mu 1, the hexagon at
# either mu) stay apart.
fig, (ax, rat) = plt.subplots(2, 1, figsize=(8, 8.5), sharex=True,
                              gridspec_kw={"height_ratios": [2.2, 1.0], "hspace": 0.06})
Re = [10**(-2 + 6*i/400) for i in range(401)]
ax.plot([r for r in Re if r < 30], [discRolling(r) for r in Re if r < 30], "k-", lw=1.2, zorder=3,
        label="disc: Ling's rolling limit, 60° (= DDA disc curve, shieldsCurve)")
ax.plot([r for r in Re if r >= 30], [discRolling(r) for r in Re if r >= 30], "k-", lw=1.2, zorder=3)
ax.plot(Re, [paphitis(r) for r in Re], "k--", lw=1.2, label="Paphitis (2001), experimental mean")
rat.axhline(1.0, color="k", lw=1.2, zorder=3, label="disc")
rat.plot(Re, [paphitis(r)/discRolling(r) for r in Re], "k--", lw=1.2, label="Paphitis (2001)")
colours = {"square": "C0", "hexagon": "C2", "rectangle2": "C3"}
markers = {"square": "s", "hexagon": "h", "rectangle2": "D"}
dodge = {"square": 0.87, "hexagon": 1.0, "rectangle2": 1.15}
# The case's mu: filled markers, solid lines; the second table (mu 1): open
# markers twice the size under dashed lines, so a mu 1 curve on top of another
# shape's still shows both.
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
        colour = colours.get(shape, "C%d" % (4 + k))
        style = dict(marker=markers.get(shape, "o"), color=colour, capsize=2,
                     ls="-" if k == 0 else "--", lw=1, mew=1.2,
                     mfc=colour if k == 0 else "none", ms=4.5 if k == 0 else 9,
                     zorder=2 if k == 0 else 1)
        ax.errorbar(x, y, yerr=[lo, hi], label=f"DDA {shape}, mu {mu} ({'/'.join(modes)})", **style)
        rat.plot([v*dodge.get(shape, 1.0) for v in x], [float(r["ratio_disc"]) for r in sel],
                 **{key: v for key, v in style.items() if key != "capsize"})
ax.set_xscale("log")
ax.set_yscale("log")
ax.set_xlim(1e-2, 1e4)
ax.set_ylim(0.015, 0.4)
ax.set_ylabel("theta_cr = tau / ((rho_s - rho_f) g d_eq)")
ax.set_title("Single angular grain on two fixed discs (DDA, Ling's forces on d_eq)")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=7.5, loc="upper right", framealpha=0.9)
rat.set_xlabel("Re* = u* d_eq / nu   (bottom panel: shapes set apart by Re* x 0.87 / 1 / 1.15)")
rat.set_ylabel("theta_cr / theta_disc")
rat.set_ylim(0.75, 3.3)
rat.grid(True, which="both", alpha=0.3)
rat.legend(fontsize=7.5, loc="upper right", ncol=2, framealpha=0.9)
fig.subplots_adjust(left=0.1, right=0.97, top=0.95, bottom=0.08)
fig.savefig(png, dpi=120)
print("wrote", png)
