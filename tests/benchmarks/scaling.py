#!/usr/bin/env python3
"""Reads the raw table of scaling.sh, keeps the fastest repetition per (code, N), fits
cost/step = a N^b by least squares in log-log (all N, and N >= 1000), prints the table and
the exponents, and draws the log-log PNG (cost per step; cost per disc-step below).

    scaling.py RAW.txt OUT.png
"""
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

LABEL = {"dda": "library, explicit integrator",
         "lean": "prototype of the proposed changes (leanExplicitBench, not the library)"}

raw, png = sys.argv[1], sys.argv[2]
best = {}
for line in open(raw):
    w = line.split()
    if not w or w[0].startswith("#"):
        continue
    code, n = w[0], int(w[1])
    wall, rss, load, cpu = float(w[5]), float(w[7]), w[8], w[9]
    sps = float(w[11])   # CPU seconds per step
    key = (code, n)
    if key not in best or sps < best[key][0]:
        best[key] = (sps, wall, rss, load, cpu)

fig, (ax, ax2) = plt.subplots(2, 1, figsize=(6.4, 7.2), sharex=True,
                              gridspec_kw={"height_ratios": [2, 1]})
print("# scaling (fastest repetition by CPU time): code discs CPU-s/step CPU-us/(disc-step) wall-s/step peakRSS[MiB] load1 cpu%")
for code in [c for c in ("dda", "lean") if any(k[0] == c for k in best)]:
    ns = np.array(sorted(n for c, n in best if c == code))
    cost = np.array([best[(code, n)][0] for n in ns])
    for n in ns:
        sps, wall, rss, load, cpu = best[(code, n)]
        print(f"# {code:5s} {n:7d} {sps:11.4e} {1e6*sps/n:8.4f} {wall:11.4e} {rss:8.1f} {load:>5s} {cpu:>4s}")

    def fit(mask):
        b, loga = np.polyfit(np.log(ns[mask]), np.log(cost[mask]), 1)
        return b, np.exp(loga)

    b_all, a_all = fit(ns > 0)
    b_big, _ = fit(ns >= 1000)
    print(f"# {code}: fit cost/step = a N^b: b = {b_all:.3f} (all N), b = {b_big:.3f} (N >= 1000)")
    xs = np.logspace(np.log10(ns.min()), np.log10(ns.max()), 50)
    line, = ax.loglog(ns, cost, "o", label=f"{LABEL.get(code, code)}")
    ax.loglog(xs, a_all*xs**b_all, "-", color=line.get_color(), alpha=0.6,
              label=f"fit: $N^{{{b_all:.3f}}}$ ($N \\geq 1000$: $N^{{{b_big:.3f}}}$)")
    ax2.semilogx(ns, 1e6*cost/ns, "o-", color=line.get_color())
    if code == "dda":
        ax.loglog(xs, cost[0]*(xs/ns[0]), ":", color="grey", label="linear ($N^1$) through the first point")

ax.set_ylabel("CPU time per step [s]")
ax.set_title("Resting hexagonal heap, explicit, one core")
ax.grid(True, which="both", alpha=0.3)
ax.legend(fontsize=7)
ax2.set_xlabel("discs N")
ax2.set_ylabel("CPU µs per disc-step")
ax2.set_ylim(bottom=0)
ax2.grid(True, which="both", alpha=0.3)
fig.tight_layout()
fig.savefig(png, dpi=120)
print(f"# plot: {png}")
