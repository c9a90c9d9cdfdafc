#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
# Runs under $DDAFOAM_PYTHON (etc/bashrc: a python3 with numpy and matplotlib), not
# whichever python3 comes first on PATH.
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

# tutorials/common (the checkout's, also for a copy of the case elsewhere)
sys.path.insert(0, os.path.join(os.environ.get("DDAFOAM_PROJECT_DIR", os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")), "tutorials", "common"))
from shields import (brownlie, paphitis, read_columns, shade_disagreement,  # noqa: E402
                     soulsby_whitehouse, table_paths)

datFile, pngFile = table_paths(__file__, "shieldsCurve", "shieldsCurve.dat",
                               "shieldsCurve.png")
t, setting = read_columns(datFile)
s = float(setting.get("s", 2.65))
g = float(setting.get("g", 9.81))
nu = float(setting.get("nu", 1e-6))
lam = float(setting.get("laminarLimit", 30))


def onReStar(d, theta):
    """Re* of a fit's theta_cr for grain size d: u* = sqrt(theta (s-1) g d)"""
    return math.sqrt(theta*(s - 1)*g*d)*d/nu


# Top: the diagram. Bottom: the DDA relative to Ling's rolling limit at the same d,
# where the brackets (0.1 - 0.2 % wide, a fraction of a marker on the top panel)
# show as bars.
fig, (ax, dev) = plt.subplots(2, 1, figsize=(8.0, 9.0), sharex=True,
                              gridspec_kw={"height_ratios": [3.2, 1.0], "hspace": 0.06})

ds = [10**(-6 + 5*i/400.0) for i in range(401)]
Re = [10**(-2 + 6*i/400.0) for i in range(401)]
ax.loglog(Re, [paphitis(r) for r in Re], color="tab:blue", lw=1.8,
          label="Paphitis (2001), mean curve")
sw = [soulsby_whitehouse(d*((s - 1)*g/nu**2)**(1/3.0)) for d in ds]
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
        ax.loglog([p[0] for p in piece], [p[1] for p in piece], style, lw=1.2, zorder=3,
                  label=label if n == 0 else None)


plotLimit(t["Re_star_ling_rolling"], t["theta_ling_rolling"], "k-",
          "Ling rolling limit $F_l + F_d \\tan 60^\\circ = W$ (analytic)")
plotLimit(t["Re_star_ling_lifting"], t["theta_ling_lifting"], "k--",
          "Ling lifting limit $F_l = W$ (analytic)")

# The DDA: theta = (lo + hi)/2 with its bracket as the error bar; open markers
# under Ling's line (zorder), which they follow to 0.04 %
yerr = [[th - lo for th, lo in zip(t["theta"], t["theta_lo"])],
        [hi - th for th, hi in zip(t["theta"], t["theta_hi"])]]
width = max((hi - lo)/th for th, lo, hi in zip(t["theta"], t["theta_lo"], t["theta_hi"]))
label = "DDA, this work (%s; brackets <= %.2g %% wide)" % (setting.get("search", "bisection"),
                                                           100*width)
ax.errorbar(t["Re_star"], t["theta"], yerr=yerr, fmt="o", ms=7, mfc="none", mew=1.2,
            color="tab:red", ecolor="tab:red", capsize=3, zorder=2, label=label)

ling = t["theta_ling_rolling"]
pct = [[100*(v/l - 1) for v, l in zip(t[k], ling)] for k in ("theta", "theta_lo", "theta_hi")]
dev.axhline(0, color="k", lw=1.2, zorder=3, label="Ling rolling limit (analytic)")
dev.errorbar(t["Re_star"], pct[0], yerr=[[m - lo for m, lo in zip(pct[0], pct[1])],
                                         [hi - m for m, hi in zip(pct[0], pct[2])]],
             fmt="o", ms=4, mfc="none", color="tab:red", ecolor="tab:red", elinewidth=1.2,
             capsize=3, zorder=2, label="DDA bracket [theta_lo, theta_hi]")
reach = max(abs(v) for row in pct for v in row)
dev.set_ylim(-1.25*reach, 1.25*reach)
dev.set_xscale("log")
dev.set_xlabel("$Re_* = u_* d/\\nu$")
dev.set_ylabel("$\\theta_{cr}/\\theta_{Ling\\ rolling} - 1$ [%]")
dev.grid(True, which="major", color="0.85", lw=0.6)
dev.legend(loc="upper center", fontsize=8, ncol=2, framealpha=0.9)

switch = [r for r, w in zip(t["Re_star"], t["regime"]) if w == "switch"]
for r in switch[:1]:
    ax.axvline(r, color="0.6", lw=0.8, zorder=0)
    dev.axvline(r, color="0.6", lw=0.8, zorder=0)
    ax.text(r*1.08, 0.0112, "laminar | turbulent\nswitch of the Ling\nlaws, Re* = %g" % lam,
            fontsize=8, color="0.35", va="bottom")

shade_disagreement(ax)
ax.set_ylabel("$\\theta_{cr} = \\rho_f u_*^2/((\\rho_s - \\rho_f)\\, g\\, d)$")
ax.set_title("Shields diagram: a grain on two fixed grains, DDA, s = %.3g" % s)
ax.grid(True, which="major", color="0.85", lw=0.6)
ax.grid(True, which="minor", color="0.93", lw=0.4)
ax.legend(loc="center right", bbox_to_anchor=(1.0, 0.5), fontsize=7.5, framealpha=0.9)
fig.subplots_adjust(left=0.11, right=0.97, top=0.95, bottom=0.07)
fig.savefig(pngFile, dpi=150)
print("Wrote", os.path.relpath(pngFile))
