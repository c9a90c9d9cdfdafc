#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
# Runs under $DDAFOAM_PYTHON (etc/bashrc: a python3 with numpy and matplotlib), not
# whichever python3 comes first on PATH.
"""Shields diagram from lingCriterion's table.

    plotShields.py [lingCriterion.dat [out.png]]

Defaults: postProcessing/lingCriterion/0/lingCriterion.dat next to this
script, and lingCriterion.png beside it. Draws on log-log (Re*, theta) axes
the analytic rolling and lifting limits of a grain on two fixed grains (Ling
1995 forces; physics.md "Single grain on a bed") and the three experimental
fits, each at its own Re* for the same grain sizes (physics.md "Experimental
Shields curve"). Needs matplotlib (Debian's python3-matplotlib); no display.
"""
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# tutorials/common (the checkout's, also for a copy of the case elsewhere)
sys.path.insert(0, os.path.join(os.environ.get("DDAFOAM_PROJECT_DIR", os.path.join(
    os.path.dirname(os.path.abspath(__file__)), "..", "..", "..")), "tutorials", "common"))
from shields import read_columns, shade_disagreement, table_paths  # noqa: E402

datFile, pngFile = table_paths(__file__, "lingCriterion", "lingCriterion.dat",
                               "lingCriterion.png")


t = read_columns(datFile)[0]
s = t["s"][0]

fig, ax = plt.subplots(figsize=(8.0, 7.0))



jumpLabel = ["Ling limits: threshold jumps at the switch (rows joined)"]


def plotLimit(ReStar, theta, regime, style, label):
    """One analytic limit through the table's rows (dots). The threshold
    jumps where the Ling laws switch from laminar to turbulent: rows on either
    side are joined by a thin dotted line, not by the limit's own line."""
    pieces, start = [], 0
    for i in range(1, len(ReStar) + 1):
        if i == len(ReStar) or (regime[i - 1] == "laminar") != (regime[i] == "laminar"):
            pieces.append((start, i))
            start = i
    for n, (a, b) in enumerate(pieces):
        ax.loglog(ReStar[a:b], theta[a:b], style, lw=2.0, ms=3,
                  label=label if n == 0 else None)
        if n > 0:
            ax.loglog(ReStar[a - 1:a + 1], theta[a - 1:a + 1], "k:", lw=0.8,
                      label=jumpLabel.pop() if jumpLabel else None)


# Analytic limits of this project (paper eq. 1 and F_l = W)
plotLimit(t["Re_star_rolling"], t["theta_rolling"], t["regime_rolling"], "k-o",
          "Rolling limit $F_l + F_d \\tan 60^\\circ = W$ (Ling 1995 forces)")
plotLimit(t["Re_star_lifting"], t["theta_lifting"], t["regime_lifting"], "k--s",
          "Lifting limit $F_l = W$ (Ling 1995 forces)")

# Experimental fits, each labelled with its source
fits = [
    ("paphitis", "Paphitis (2001), mean curve", "tab:blue", "-"),
    ("soulsby_whitehouse", "Soulsby & Whitehouse (1997)", "tab:orange", "-."),
    ("brownlie", "Brownlie (1981)", "tab:green", ":"),
]
for key, source, colour, style in fits:
    ax.loglog(t["Re_star_" + key], t["theta_" + key], color=colour,
              ls=style, lw=1.8, label=source)

# The laminar-turbulent switch of the Ling laws, where the rolling limit
# jumps (rows marked 'switch' sit on it).
switch = [r for r, w in zip(t["Re_star_rolling"], t["regime_rolling"]) if w == "switch"]
if switch:
    ax.axvline(switch[0], color="0.6", lw=0.8, zorder=0)
    ax.text(switch[0]*1.08, 1.8, "laminar | turbulent\nswitch of the Ling\nlaws, Re* = %g"
            % switch[0], fontsize=8, color="0.35", va="top")

shade_disagreement(ax)
ax.set_xlabel("$Re_* = u_* d/\\nu$")
ax.set_ylabel("$\\theta = \\tau/((\\rho_s - \\rho_f)\\, g\\, d)$")
ax.set_title("Shields diagram: a grain on two fixed grains, s = %.3g" % s)
ax.grid(True, which="major", color="0.85", lw=0.6)
ax.grid(True, which="minor", color="0.93", lw=0.4)
# Below the axes, so that every curve stays visible: the Ling limits in the
# first column (the jump note last), the experimental fits in the second.
handles, labels = ax.get_legend_handles_labels()
order = sorted(range(len(labels)),
               key=lambda i: ("Ling" not in labels[i], labels[i].startswith("Ling limits"), i))
ax.legend([handles[i] for i in order], [labels[i] for i in order],
          loc="upper center", bbox_to_anchor=(0.5, -0.11), ncol=2, fontsize=8,
          frameon=False)
fig.tight_layout()
fig.savefig(pngFile, dpi=150)
print("Wrote", os.path.relpath(pngFile))
