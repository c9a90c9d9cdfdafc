#!/usr/bin/env python3
"""Shields diagram from shieldsCurve's table.

    plotShieldsCurve.py [shieldsCurve.dat [out.png]]

Defaults: postProcessing/shieldsCurve/0/shieldsCurve.dat next to this script,
and shieldsCurve.png beside it. Draws on log-log (Re*, theta) axes the DDA's
critical Shields numbers with their brackets [theta_lo, theta_hi] as error bars,
Ling's analytic rolling and lifting limits (physics.md "Single grain on a
bed"), and the experimental fits of physics.md "Experimental Shields curve":
Paphitis (2001) in Re*, Soulsby & Whitehouse (1997) in D* and Brownlie (1981)
in Re_p, the last two put on Re* axes parametrically in d. Needs matplotlib
(Debian's python3-matplotlib); no display.
"""
import math
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
datFile = sys.argv[1] if len(sys.argv) > 1 else \
    os.path.join(here, "postProcessing", "shieldsCurve", "0", "shieldsCurve.dat")
pngFile = sys.argv[2] if len(sys.argv) > 2 else \
    os.path.join(os.path.dirname(datFile), "shieldsCurve.png")


def readTable(path):
    """(columns by the names of the first '#' line, settings of the second)"""
    with open(path) as f:
        lines = [l.split() for l in f if l.strip()]
    comments = [l for l in lines if l[0] == "#"]
    header = comments[0][1:]
    words = comments[1][2:] if len(comments) > 1 and comments[1][1] == "settings:" else []
    settings = dict(zip(words[0::2], words[1::2]))
    rows = [l for l in lines if l[0] != "#"]
    table = {}
    for i, name in enumerate(header):
        col = [r[i] for r in rows]
        try:
            table[name] = [float(x) for x in col]
        except ValueError:
            table[name] = col
    return table, settings


t, setting = readTable(datFile)
s = float(setting.get("s", 2.65))
g = float(setting.get("g", 9.81))
nu = float(setting.get("nu", 1e-6))
lam = float(setting.get("laminarLimit", 30))


# Experimental fits (physics.md, "Experimental Shields curve"), each in its variable
def paphitis(Re):
    return 0.188/(1 + Re) + 0.0475*(1 - 0.699*math.exp(-0.015*Re))


def soulsbyWhitehouse(Dstar):
    return 0.30/(1 + 1.2*Dstar) + 0.055*(1 - math.exp(-0.020*Dstar))


def brownlie(Rep):
    return 0.22*Rep**-0.6 + 0.06*10**(-7.7*Rep**-0.6)


def onReStar(d, theta):
    """Re* of a fit's theta_cr for grain size d: u* = sqrt(theta (s-1) g d)"""
    return math.sqrt(theta*(s - 1)*g*d)*d/nu


fig, ax = plt.subplots(figsize=(8.0, 7.0))

ds = [10**(-6 + 5*i/400.0) for i in range(401)]
Re = [10**(-2 + 6*i/400.0) for i in range(401)]
ax.loglog(Re, [paphitis(r) for r in Re], color="tab:blue", lw=1.8,
          label="Paphitis (2001), mean curve")
sw = [soulsbyWhitehouse(d*((s - 1)*g/nu**2)**(1/3.0)) for d in ds]
ax.loglog([onReStar(d, th) for d, th in zip(ds, sw)], sw, color="tab:orange", ls="-.",
          lw=1.8, label="Soulsby & Whitehouse (1997)")
br = [brownlie(math.sqrt((s - 1)*g*d)*d/nu) for d in ds]
ax.loglog([onReStar(d, th) for d, th in zip(ds, br)], br, color="tab:green", ls=":",
          lw=1.8, label="Brownlie (1981)")


def plotLimit(ReStar, theta, style, label):
    """An analytic limit through the table's rows, broken where the Ling laws
    switch from laminar to turbulent (the threshold jumps there)."""
    lo = [(r, th) for r, th in zip(ReStar, theta) if r < lam]
    hi = [(r, th) for r, th in zip(ReStar, theta) if r >= lam]
    for n, piece in enumerate(p for p in (lo, hi) if p):
        ax.loglog([p[0] for p in piece], [p[1] for p in piece], style, lw=1.5,
                  label=label if n == 0 else None)


plotLimit(t["Re_star_ling_rolling"], t["theta_ling_rolling"], "k-",
          "Ling rolling limit $F_l + F_d \\tan 60^\\circ = W$ (analytic)")
plotLimit(t["Re_star_ling_lifting"], t["theta_ling_lifting"], "k--",
          "Ling lifting limit $F_l = W$ (analytic)")

# The DDA: theta = (lo + hi)/2 with its bracket as the error bar
yerr = [[th - lo for th, lo in zip(t["theta"], t["theta_lo"])],
        [hi - th for th, hi in zip(t["theta"], t["theta_hi"])]]
width = max((hi - lo)/th for th, lo, hi in zip(t["theta"], t["theta_lo"], t["theta_hi"]))
ax.errorbar(t["Re_star"], t["theta"], yerr=yerr, fmt="o", ms=5, mfc="none",
            color="tab:red", ecolor="tab:red", capsize=2,
            label="DDA, this work (%s; brackets <= %.2g %% wide)"
                  % (setting.get("search", "bisection"), 100*width))
switch = [r for r, w in zip(t["Re_star"], t["regime"]) if w == "switch"]
for r in switch[:1]:
    ax.axvline(r, color="0.6", lw=0.8, zorder=0)
    ax.text(r*1.08, 1.5, "laminar | turbulent\nswitch of the Ling\nlaws, Re* = %g" % lam,
            fontsize=8, color="0.35", va="top")

ax.axvspan(1e-3, 1.0, color="0.93", zorder=-1)
ax.text(0.026, 0.0115,
        "Below Re* ~ 1 the experimental\nfits disagree with one another\nby a factor of several",
        fontsize=9, va="bottom")
ax.set_xlim(0.02, 1e4)
ax.set_ylim(0.01, 2.0)
ax.set_xlabel("$Re_* = u_* d/\\nu$")
ax.set_ylabel("$\\theta_{cr} = \\rho_f u_*^2/((\\rho_s - \\rho_f)\\, g\\, d)$")
ax.set_title("Shields diagram: a grain on two fixed grains, DDA, s = %.3g" % s)
ax.grid(True, which="major", color="0.85", lw=0.6)
ax.grid(True, which="minor", color="0.93", lw=0.4)
ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2, fontsize=8, frameon=False)
fig.tight_layout()
fig.savefig(pngFile, dpi=150)
print("Wrote", os.path.relpath(pngFile))
