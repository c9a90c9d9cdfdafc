#!/usr/bin/env python3
"""plotDune.py: PNG snapshots of the dune case (reconstructed, serial layout).

    plotDune.py CASE TIME [TIME ...]

For each TIME (a time folder with U, wallShearStress and the cell centres C
of `postProcess -func writeCellCentres`; discs from TIME/discs.csv, or from
constant/discs.csv when the folder has none, i.e. before the coupled run):
    CASE/snapshots/flow-<TIME>.png   the streamwise velocity Ux over the whole
        channel, and a close-up of the heap with the discs coloured by their
        displacement from constant/discs.csv (in diameters) and the bed line
    CASE/snapshots/bedShear.png      the signed bed u* = sign(-tau_x)
        sqrt(|tau|) along the bed at every TIME (negative: reversed flow), the
        grains' own u* (TIME/grainForces.csv) as dots, and the bed line below
Prints, per TIME, the grains displaced by more than 0.1 d and 0.5 d.
Needs numpy and matplotlib (Debian's python3: ${DDAFOAM_PYTHON}).
"""
import csv
import os
import re
import sys

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt                      # noqa: E402
import matplotlib.tri as mtri                        # noqa: E402
from matplotlib.collections import PatchCollection  # noqa: E402
from matplotlib.patches import Circle               # noqa: E402


def _list_after(text, start):
    """The values of the `nonuniform List<...> N (...)` or `uniform v` that
    follows position start: an (N,) or (N, 3) array (uniform: one row)."""
    m = re.compile(r"(nonuniform\s+List<(\w+)>\s*(\d+)\s*\(|uniform\s+)").search(text, start)
    if m.group(0).startswith("uniform"):
        rest = text[m.end():].lstrip()
        if rest.startswith("("):
            return np.array([[float(v) for v in rest[1:rest.index(")")].split()]])
        return np.array([float(rest.split(";")[0])])
    n, body = int(m.group(3)), text[m.end():]
    if m.group(2) == "scalar":
        return np.array(body[:body.index(")")].split()[:n], dtype=float)
    vals = re.findall(r"\(([^()]*)\)", body[:body.index("\n)")])[:n]
    return np.array([[float(v) for v in t.split()] for t in vals])


def internal(path):
    text = open(path).read()
    return _list_after(text, text.index("internalField"))


def patch(path, name):
    text = open(path).read()
    b = text.index("boundaryField")
    m = re.search(r"\n\s*" + re.escape(name) + r"\s*\n\s*\{", text[b:])
    body = b + m.end()
    return _list_after(text, text.index("value", body))


def discs(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return np.array([[float(r["x"]), float(r["y"]), float(r["d"]), float(r.get("fixed", 0))] for r in rows])


def grain_forces(path):
    if not os.path.isfile(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows:
        return None
    return np.array([[float(r["x"]), float(r["uStar"]), float(r["tauX"])] for r in rows])


def main():
    case, times = sys.argv[1], sys.argv[2:]
    out = os.path.join(case, "snapshots")
    os.makedirs(out, exist_ok=True)
    ref = discs(os.path.join(case, "constant", "discs.csv"))
    d = ref[:, 2].max()
    free = ref[:, 3] == 0
    shear = []
    for t in times:
        folder = os.path.join(case, t)
        cur = discs(os.path.join(folder, "discs.csv")) if os.path.isfile(os.path.join(folder, "discs.csv")) else ref
        disp = np.hypot(cur[:, 0] - ref[:, 0], cur[:, 1] - ref[:, 1]) / d
        print(f"plotDune: t = {t} s: {np.sum(disp[free] > 0.1)} grains moved > 0.1 d, "
              f"{np.sum(disp[free] > 0.5)} > 0.5 d, largest {disp[free].max():.3g} d")
        C = internal(os.path.join(folder, "C"))
        U = internal(os.path.join(folder, "U"))
        bedC = patch(os.path.join(folder, "C"), "bed")
        tau = patch(os.path.join(folder, "wallShearStress"), "bed")
        order = np.argsort(bedC[:, 0])
        bx, by = bedC[order, 0], bedC[order, 1]
        tx = tau[order, 0] if len(tau) == len(bedC) else np.zeros_like(bx)
        shear.append((t, bx, by, np.sign(-tx) * np.sqrt(np.hypot(tau[order, 0], tau[order, 1])),
                      grain_forces(os.path.join(folder, "grainForces.csv"))))

        # the cells' centres triangulated; triangles below the bed line masked
        tri = mtri.Triangulation(C[:, 0], C[:, 1])
        cx = C[tri.triangles, 0].mean(axis=1)
        cy = C[tri.triangles, 1].mean(axis=1)
        tri.set_mask(cy < np.interp(cx, bx, by))
        umax = max(0.05, np.percentile(U[:, 0], 99.5))
        fig, (a0, a1) = plt.subplots(2, 1, figsize=(11, 7.5), gridspec_kw={"height_ratios": [1, 1.5]})
        for ax in (a0, a1):
            cf = ax.tricontourf(tri, U[:, 0], levels=np.linspace(-0.25 * umax, umax, 26), cmap="viridis", extend="both")
            ax.plot(bx, by, "k-", lw=0.8)
            ax.set_aspect("equal")
        fig.colorbar(cf, ax=a0, label="Ux [m/s]", shrink=0.8)
        a0.set_xlim(C[:, 0].min(), C[:, 0].max())
        a0.set_title(f"t = {t} s: streamwise velocity")
        circles = [Circle((x, y), 0.5 * dd) for x, y, dd, _ in cur]
        pc = PatchCollection(circles, cmap="inferno_r", edgecolor="0.3", linewidth=0.2)
        pc.set_array(disp)
        pc.set_clim(0, max(1.0, disp.max()))
        a1.add_collection(pc)
        fig.colorbar(pc, ax=a1, label="grain displacement [d]", shrink=0.8)
        xs = ref[:, 0]
        a1.set_xlim(xs.min() - 5 * d, xs.max() + 15 * d)
        a1.set_ylim(0, ref[:, 1].max() + 8 * d)
        a1.set_title("the heap: grains coloured by displacement, bed patch (black), Ux")
        a1.set_xlabel("x [m]")
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"flow-{t}.png"), dpi=110)
        plt.close(fig)

    fig, (a0, a1) = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True, gridspec_kw={"height_ratios": [2.5, 1]})
    for t, bx, by, us, gf in shear:
        line, = a0.plot(bx, us, lw=1, label=f"t = {t} s")
        if gf is not None:
            a0.plot(gf[:, 0], np.sign(-gf[:, 2]) * gf[:, 1], ".", ms=3, color=line.get_color())
        a1.plot(bx, by, lw=1, color=line.get_color())
    a0.axhline(0, color="k", lw=0.5)
    a0.set_ylabel("bed u* = sign(-tau_x) sqrt(|tau|) [m/s]")
    a0.legend(fontsize=8)
    a0.set_title("bed shear along the bed (lines: faces; dots: grains' u*)")
    a1.set_ylabel("bed y [m]")
    a1.set_xlabel("x [m]")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bedShear.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
