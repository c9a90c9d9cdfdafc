#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
# Runs under $DDAFOAM_PYTHON (etc/bashrc: a python3 with numpy and matplotlib), not
# whichever python3 comes first on PATH.
"""Plots of landformShields (paper 7.2, Figs. 6 and 7 analogues).

    landformShields.png   theta_cr against Re* of the bedforms, one curve per
                          side angle alpha, with the flat-bed single-grain
                          curve (Ling's rolling limit, and the DDA's own
                          single-grain curve of shieldsCurve when its tutorial
                          has been run) and the Paphitis (2001) fit
    snapshots/<tag>/snapshots.png   the heap at several instants of a run
                          above the threshold, grains coloured by their
                          displacement from the run's start [d]

Usage: plotLandformShields.py [case folder]   (default: the current folder)
"""
import csv
import glob
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import EllipseCollection
import numpy as np


def read_table(path):
    with open(path) as f:
        lines = [l for l in f if l.strip()]
    header = lines[0].lstrip("#").split()
    rows = [l.split() for l in lines if not l.startswith("#")]
    table = {}
    for i, h in enumerate(header):
        try:
            table[h] = np.array([float(r[i]) for r in rows])
        except (ValueError, IndexError):  # a word column (mode, regime): not plotted
            pass
    return table


def shear_source(out):
    """The shear of the table's header: '# nBase .. shear <profile> ..'."""
    names = {"uniform": "prescribed uniform shear", "crestSpeedUp": "prescribed shear, crest speed-up",
             "wallShear": "bed shear of the coupled solver"}
    with open(os.path.join(out, "landformShields.dat")) as f:
        for line in f:
            words = line.lstrip("#").split()
            if line.startswith("#") and "shear" in words[:-1]:
                return names.get(words[words.index("shear") + 1], "shear")
    return "shear"


def shields_plot(out, case):
    t = read_table(os.path.join(out, "landformShields.dat"))
    flat = read_table(os.path.join(out, "flatBed.dat"))
    fig, ax = plt.subplots(figsize=(11, 5.2))
    for a in sorted(set(t["alpha"])):
        m = t["alpha"] == a
        order = np.argsort(t["Re_star"][m])
        re, th = t["Re_star"][m][order], t["theta"][m][order]
        lo, hi = t["theta_lo"][m][order], t["theta_hi"][m][order]
        ax.errorbar(re, th, yerr=[th - lo, hi - th], marker="o", ms=4, capsize=2,
                    label="landform, alpha = %g deg (DDA, this work)" % a)
    ax.plot(flat["Re_star"], flat["theta_ling_rolling"], "k--", lw=1.2,
            label="flat bed, single grain: Ling (1995) rolling limit")
    single = os.path.join(case, "..", "..", "singleGrain", "shieldsCurve", "postProcessing",
                          "shieldsCurve", "0", "shieldsCurve.dat")
    if os.path.exists(single):
        try:
            s = read_table(single)
            ax.plot(s["Re_star"], s["theta"], "k:", marker=".", lw=1,
                    label="flat bed, single grain: DDA (shieldsCurve)")
        except Exception as e:  # a table being rewritten: skip it
            print("skipping", single, e)
    ax.plot(flat["Re_star"], flat["theta_paphitis"], "k-", lw=1.5,
            label="experimental, flat bed: Paphitis (2001)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(r"$Re^* = u^*_0 d/\nu$")
    ax.set_ylabel(r"$\theta_{cr} = \rho_f u_0^{*2}/((\rho_s-\rho_f) g d)$")
    ax.set_title("Incipient transport of triangular bedforms (%s)\n" % shear_source(out)
                 + "threshold: sediment flux q* >= q*_c (see landformShieldsDict)",
                 fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "landformShields.png"), dpi=130)
    plt.close(fig)


def read_snapshot(path):
    with open(path) as f:
        title = f.readline().lstrip("#").strip()
        rows = list(csv.DictReader(f))
    cols = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    return title, cols


def snapshot_plot(folder, panels=6):
    files = sorted(glob.glob(os.path.join(folder, "snapshot_*.csv")),
                   key=lambda p: int(p.rsplit("_", 1)[1].split(".")[0]))
    if not files:
        return
    pick = np.unique(np.linspace(0, len(files) - 1, min(panels, len(files))).round().astype(int))
    fig, axes = plt.subplots(len(pick), 1, figsize=(10, 1.9*len(pick)), sharex=True)
    axes = np.atleast_1d(axes)
    vmax = 1.0
    snaps = [read_snapshot(files[k]) for k in pick]
    first = snaps[0][1]
    d0 = first["d"][0]
    xlim = (first["x"].min() - d0, first["x"].max() + d0)
    ytop = max(np.max(np.where(np.abs(c["x"]) < xlim[1], c["y"], 0)) for _, c in snaps)
    ylim = (0, min(ytop, 2*first["y"].max()) + 2*d0)
    for ax, (title, c) in zip(axes, snaps):
        col = EllipseCollection(c["d"], c["d"], np.zeros_like(c["d"]), units="xy",
                                offsets=np.column_stack([c["x"], c["y"]]),
                                transOffset=ax.transData, cmap="viridis",
                                edgecolors="none")
        col.set_array(np.minimum(c["displacement_over_d"], vmax))
        col.set_clim(0, vmax)
        ax.add_collection(col)
        ax.set_aspect("equal")
        ax.set_xlim(*xlim)
        ax.set_ylim(*ylim)
        ax.set_title(title, fontsize=8)
        ax.tick_params(labelsize=7)
    fig.colorbar(col, ax=list(axes), label="displacement / d (clipped at 1)", shrink=0.8)
    axes[-1].set_xlabel("x [m]  (flow from left to right; crest at x = 0)")
    fig.savefig(os.path.join(folder, "snapshots.png"), dpi=120)
    plt.close(fig)


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else "."
    out = os.path.join(case, "postProcessing", "landformShields", "0")
    shields_plot(out, case)
    print("wrote", os.path.join(out, "landformShields.png"))
    for folder in sorted(glob.glob(os.path.join(out, "snapshots", "*"))):
        snapshot_plot(folder)
        print("wrote", os.path.join(folder, "snapshots.png"))


if __name__ == "__main__":
    main()
