#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
# Runs under $DDAFOAM_PYTHON (etc/bashrc: a python3 with numpy and matplotlib).
"""Figures of the two-way coupled threshold study (coupledThreshold.py).

    plotCoupledThreshold.py CASE [OUTDIR] [--d D]

Reads CASE/postProcessing/coupledThreshold/0/{coupledThreshold.dat, flatBed.dat,
snapshots/*.csv} and the onset's flow (CASE/points/.../<time>/{U,C}); writes
into OUTDIR (default the same postProcessing folder):
    fig6.png  theta against Re* for every alpha: the two-way threshold (filled,
              the bracket as a bar), the one-way one (open), Ling's flat-bed
              rolling curve and the Paphitis (2001) fit
    fig7.png  per alpha at the size D (default: the one nearest 1 mm), the
              streamwise velocity over the heap at the onset and the grains
              coloured by their displacement since the release, in d
Colour scales are fixed (Ux/Ubar in [-0.4, 1.6], displacement in [0, 1] d).
"""
import csv
import math
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt                      # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle               # noqa: E402

from coupledThreshold import read_table             # noqa: E402

COLOURS = {10: "#1b9e77", 15: "#d95f02", 20: "#7570b3", 25: "#e7298a"}
MARKERS = {10: "o", 15: "s", 20: "^", 25: "D"}


def internal(path):
    """internalField of an ascii field: (N,) or (N, 3) array."""
    text = open(path).read()
    start = text.index("internalField")
    m = re.compile(r"nonuniform\s+List<(\w+)>\s*(\d+)\s*\(").search(text, start)
    n, body = int(m.group(2)), text[m.end():]
    if m.group(1) == "scalar":
        return np.array(body[:body.index(")")].split()[:n], dtype=float)
    vals = re.findall(r"\(([^()]*)\)", body[:body.index("\n)")])[:n]
    return np.array([[float(v) for v in t.split()] for t in vals])


def fig6(rows, flat, out):
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    f = np.array([[r["Re_star"], r["theta_ling_rolling"]] for r in flat])
    p = np.array([[r["Re_star_paphitis"], r["theta_paphitis"]] for r in flat])
    ax.plot(f[:, 0], f[:, 1], "k-", lw=1.5, label="flat bed, single grain (Ling rolling, DDA library)")
    ax.plot(p[:, 0], p[:, 1], "k--", lw=1, label="Paphitis (2001)")
    for a in sorted({r["alpha"] for r in rows}):
        rs = sorted((r for r in rows if r["alpha"] == a), key=lambda r: r["d"])
        c, m = COLOURS.get(int(a), "grey"), MARKERS.get(int(a), "o")
        x = [r["Re_star"] for r in rs]
        y = [r["theta"] for r in rs]
        err = [[r["theta"] - r["theta_lo"] for r in rs], [r["theta_hi"] - r["theta"] for r in rs]]
        ax.errorbar(x, y, yerr=err, color=c, marker=m, ls="-", lw=1.2, ms=7, capsize=3,
                    label="two-way, alpha = %g deg" % a)
        ax.plot([r["Re_star_oneWay"] for r in rs], [r["theta_oneWay"] for r in rs], color=c,
                marker=m, ls=":", mfc="none", ms=7, label="one-way, alpha = %g deg" % a)
    ax.set_xscale("log")
    ax.set_yscale("log")
    xs = [r["Re_star"] for r in rows] + [r["Re_star_oneWay"] for r in rows]
    ax.set_xlim(min(xs) / 2, max(xs) * 2)
    ys = [r["theta_lo"] for r in rows] + [r["theta_oneWay"] for r in rows]
    ax.set_ylim(min(ys) / 1.5, 0.2)
    ax.set_xlabel(r"$Re_* = u_{*0}\, d/\nu$ [-]  (approach-flow $u_{*0}$)")
    ax.set_ylabel(r"$\theta = u_{*0}^2/((s-1)\, g\, d)$ [-]")
    ax.set_title("Threshold of triangular bedforms, two-way coupled ddaPisoFoam (paper Fig. 6)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=130)
    plt.close(fig)


def fig7(case, rows, d_want, out):
    snapdir = os.path.join(case, "postProcessing", "coupledThreshold", "0", "snapshots")
    sizes = sorted({r["d"] for r in rows})
    d = min(sizes, key=lambda s: abs(math.log(s / d_want)))
    pts = sorted((r for r in rows if r["d"] == d), key=lambda r: r["alpha"])
    height = 2.3 * len(pts) + 1.3
    fig, axes = plt.subplots(len(pts), 1, figsize=(9, height), squeeze=False)
    fig.subplots_adjust(left=0.07, right=0.98, top=1 - 0.35 / height, bottom=1.25 / height,
                        hspace=0.45)
    for ax, r in zip(axes[:, 0], pts):
        name = "alpha%.10g_d%.10g" % (r["alpha"], r["d"])
        path = os.path.join(snapdir, name + ".csv")
        head = open(path).readline()
        run = re.search(r"run (\S+);", head).group(1)
        t_snap = re.search(r"t_snapshot (\S+)", head).group(1)
        grains = list(csv.DictReader(line for line in open(path) if not line.startswith("#")))
        x0 = np.array([float(g["x0"]) for g in grains]) / d
        xs = np.array([float(g["x"]) for g in grains]) / d
        ys = np.array([float(g["y"]) for g in grains]) / d
        disp = np.array([float(g["displacement"]) for g in grains])
        fixed = np.array([g["fixed"] == "1" for g in grains])
        lo, hi = x0.min() - 8, x0.max() + 16
        top = ys.max() + 8
        tdir = os.path.join(case, run, t_snap)
        C = internal(os.path.join(tdir, "C"))
        U = internal(os.path.join(tdir, "U"))
        keep = (C[:, 0] / d > lo - 2) & (C[:, 0] / d < hi + 2) & (C[:, 1] / d < top + 2)
        ubar = r["Ubar"]
        tc = ax.tricontourf(C[keep, 0] / d, C[keep, 1] / d, U[keep, 0] / ubar,
                            levels=np.linspace(-0.4, 1.6, 21), cmap="RdBu_r", extend="both")
        patches = [Circle((x, y), 0.5) for x, y in zip(xs, ys)]
        pc = PatchCollection(patches, cmap="viridis", edgecolor="k", linewidth=0.2)
        pc.set_array(np.where(fixed, 0.0, disp))
        pc.set_clim(0, 1)
        ax.add_collection(pc)
        for x, y in zip(xs[fixed], ys[fixed]):
            ax.add_patch(Circle((x, y), 0.5, fc="0.6", ec="k", lw=0.2))
        ax.set_xlim(lo, hi)
        ax.set_ylim(0, top)
        ax.set_aspect("equal")
        ax.set_title("alpha = %g deg, d = %g mm: onset at theta = %.4g (Re* = %.3g), t = %.3g s after"
                     " release; %d grains moved > 0.25 d" % (r["alpha"], 1e3 * d, r["theta"],
                                                             r["Re_star"], r["t_onset"], r["moved"]),
                     fontsize=8)
        ax.set_xlabel("x/d from the crest [-] (flow to the right)")
        ax.set_ylabel("y/d [-]")
    cb = fig.colorbar(tc, cax=fig.add_axes([0.07, 0.5 / height, 0.4, 0.12 / height]),
                      orientation="horizontal")
    cb.set_label(r"$U_x/U_{bar}$ at the onset [-]", fontsize=8)
    cb = fig.colorbar(pc, cax=fig.add_axes([0.57, 0.5 / height, 0.4, 0.12 / height]),
                      orientation="horizontal")
    cb.set_label("grain displacement since the release [d] (grey: fixed base)", fontsize=8)
    fig.savefig(out, dpi=130)
    plt.close(fig)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    d_want = 1e-3
    if "--d" in sys.argv:
        d_want = float(sys.argv[sys.argv.index("--d") + 1])
        args.remove(sys.argv[sys.argv.index("--d") + 1])
    case = args[0] if args else "."
    src = os.path.join(case, "postProcessing", "coupledThreshold", "0")
    out = args[1] if len(args) > 1 else src
    os.makedirs(out, exist_ok=True)
    rows = read_table(os.path.join(src, "coupledThreshold.dat"))
    if not rows:
        sys.exit("plotCoupledThreshold.py: no rows in " + src)
    flat = read_table(os.path.join(src, "flatBed.dat"))
    fig6(rows, flat, os.path.join(out, "fig6.png"))
    have = [r for r in rows if r["moved"] >= 0 and os.path.exists(os.path.join(
        src, "snapshots", "alpha%.10g_d%.10g.csv" % (r["alpha"], r["d"])))]
    if have:
        fig7(case, have, d_want, os.path.join(out, "fig7.png"))
    print("plotCoupledThreshold.py: wrote %s" % ", ".join(
        os.path.join(out, f) for f in ("fig6.png", "fig7.png") if os.path.exists(os.path.join(out, f))))


if __name__ == "__main__":
    main()
