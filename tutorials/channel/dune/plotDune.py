#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
"""plotDune.py: PNG snapshots of the dune case (reconstructed, serial layout).

    plotDune.py CASE TIME [TIME ...]

For each TIME (a time folder with U, wallShearStress and the cell centres C
of `postProcess -func writeCellCentres`; discs from TIME/discs.csv, or from
constant/discs.csv when the folder has none, i.e. before the coupled run):
    CASE/snapshots/flow-<TIME>.png   the streamwise velocity Ux over the whole
        channel, and a close-up of the heap with the discs coloured by their
        displacement from constant/discs.csv (in diameters), the grains in
        flight (TIME/flightState.csv) rimmed in cyan, and the bed line; the
        Ux and displacement colour scales are the same in every frame
    CASE/snapshots/bedShear.png      the signed bed u* = sign(-tau_x)
        sqrt(|tau|) along the bed at every TIME (negative: reversed flow), the
        grains' own u* (TIME/grainForces.csv) as dots, and the bed line below
    CASE/snapshots/sedimentFlux.png  postProcessing/ddaCoupling/*/sedimentFlux.dat
        against time: the flux per unit width through each gate (running
        mean), the net grains across each gate, the grains out of the domain
        and (coupling.dat) in flight
Prints, per TIME, the grains displaced by more than 0.1 d and 0.5 d, and in flight.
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
from matplotlib.ticker import MaxNLocator           # noqa: E402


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


def flight_state(path, n):
    """inFlight per disc from TIME/flightState.csv (all 0 when absent)."""
    state = np.zeros(n, dtype=bool)
    if os.path.isfile(path):
        with open(path) as f:
            for r in csv.DictReader(f):
                state[int(r["id"])] = r["inFlight"] == "1"
    return state


def read_table(path):
    """The columns of a postProcessing .dat file: header '# name name ...', then rows."""
    with open(path) as f:
        lines = f.readlines()
    names = lines[0][1:].split()
    rows = np.array([[float(v) for v in l.split()] for l in lines if not l.startswith("#")])
    return {n: rows[:, k] for k, n in enumerate(names)} if len(rows) else None


def plot_flux(case, out):
    """snapshots/sedimentFlux.png from postProcessing/ddaCoupling/<start>/sedimentFlux.dat
    (the runs' files joined in time): the flux through each gate, as a running mean, the
    net grains across each gate and the grains in flight / out of the domain."""
    base = os.path.join(case, "postProcessing", "ddaCoupling")
    starts = sorted((d for d in os.listdir(base) if os.path.isfile(os.path.join(base, d, "sedimentFlux.dat"))),
                    key=float) if os.path.isdir(base) else []
    if not starts:
        return
    parts = [read_table(os.path.join(base, t, "sedimentFlux.dat")) for t in starts]
    parts = [p for p in parts if p is not None]
    flux = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    cpl = [read_table(os.path.join(base, t, "coupling.dat")) for t in starts]
    cpl = [c for c in cpl if c is not None and "inFlight" in c]
    gates = [k[2:] for k in flux if k.startswith("q_")]
    t, dt = flux["time"], flux["deltaT"]
    window = 0.05                                   # [s], the running mean of q
    n = max(1, int(round(window / np.median(dt))))
    fig, (a0, a1) = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for g in gates:
        q = flux["q_" + g]
        kernel = np.ones(n) / n
        line, = a0.plot(t, np.convolve(q, kernel, mode="same"), lw=1.2, label=f"gate x = {g} m")
        a1.step(t, flux["N_" + g], where="post", lw=1.2, color=line.get_color(), label=f"net grains across x = {g} m")
    a0.axhline(0, color="k", lw=0.5)
    a0.set_ylabel(f"q [m$^2$/s] (running mean over {window:g} s)")
    a0.set_title("sediment flux per unit width through the gates (grain area pi d$^2$/4, downstream +)")
    a0.legend(fontsize=8)
    a1.step(t, flux["leftDomain"] - flux["returned"], where="post", color="0.3", ls="--", lw=1,
            label="grains out of the domain")
    if cpl:
        a1.plot(np.concatenate([c["time"] for c in cpl]), np.concatenate([c["inFlight"] for c in cpl]),
                color="tab:red", lw=0.8, alpha=0.7, label="grains in flight")
    a1.set_ylabel("number of grains [-]")
    a1.set_xlabel("time t [s]")
    a1.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "sedimentFlux.png"), dpi=110)
    plt.close(fig)


def main():
    case, times = sys.argv[1], sys.argv[2:]
    out = os.path.join(case, "snapshots")
    os.makedirs(out, exist_ok=True)
    ref = discs(os.path.join(case, "constant", "discs.csv"))
    d = ref[:, 2].max()
    free = ref[:, 3] == 0

    # the frames, read once; the colour scales are the same for all of them
    frames = []
    for t in times:
        folder = os.path.join(case, t)
        cur = discs(os.path.join(folder, "discs.csv")) if os.path.isfile(os.path.join(folder, "discs.csv")) else ref
        disp = np.hypot(cur[:, 0] - ref[:, 0], cur[:, 1] - ref[:, 1]) / d
        flying = flight_state(os.path.join(folder, "flightState.csv"), len(cur))
        print(f"plotDune: t = {t} s: {np.sum(disp[free] > 0.1)} grains moved > 0.1 d, "
              f"{np.sum(disp[free] > 0.5)} > 0.5 d, largest {disp[free].max():.3g} d, {flying.sum()} in flight")
        C = internal(os.path.join(folder, "C"))
        U = internal(os.path.join(folder, "U"))
        bedC = patch(os.path.join(folder, "C"), "bed")
        tau = patch(os.path.join(folder, "wallShearStress"), "bed")
        order = np.argsort(bedC[:, 0])
        bx, by = bedC[order, 0], bedC[order, 1]
        tx = tau[order, 0] if len(tau) == len(bedC) else np.zeros_like(bx)
        frames.append(dict(t=t, cur=cur, disp=disp, flying=flying, C=C, U=U, bx=bx, by=by,
                           us=np.sign(-tx) * np.sqrt(np.hypot(tau[order, 0], tau[order, 1])),
                           gf=grain_forces(os.path.join(folder, "grainForces.csv"))))
    umax = max(0.05, max(np.percentile(f["U"][:, 0], 99.5) for f in frames))
    levels = np.linspace(-0.25 * umax, umax, 26)
    uTicks = [v for v in MaxNLocator(6).tick_values(levels[0], levels[-1]) if levels[0] <= v <= levels[-1]]
    dispMax = max(1.0, max(f["disp"].max() for f in frames))
    xs = ref[:, 0]
    xlim = (xs.min() - 5 * d, xs.max() + 15 * d)
    top = ref[:, 1].max() + 8 * d
    for f in frames:
        inView = (f["cur"][:, 0] > xlim[0]) & (f["cur"][:, 0] < xlim[1])
        if np.any(inView):
            top = max(top, f["cur"][inView, 1].max() + 2 * d)

    for f in frames:
        C, U, bx, by, cur = f["C"], f["U"], f["bx"], f["by"], f["cur"]
        # the cells' centres triangulated; triangles below the bed line masked
        tri = mtri.Triangulation(C[:, 0], C[:, 1])
        cx = C[tri.triangles, 0].mean(axis=1)
        cy = C[tri.triangles, 1].mean(axis=1)
        tri.set_mask(cy < np.interp(cx, bx, by))
        fig, (a0, a1) = plt.subplots(2, 1, figsize=(11, 7.5), gridspec_kw={"height_ratios": [1, 1.5]})
        for ax in (a0, a1):
            cf = ax.tricontourf(tri, U[:, 0], levels=levels, cmap="viridis", extend="both")
            ax.plot(bx, by, "k-", lw=0.8)
            ax.set_aspect("equal")
            ax.set_xlabel("x [m]")
            ax.set_ylabel("y [m]")
        fig.colorbar(cf, ax=a0, label="Ux [m/s]", shrink=0.8, ticks=uTicks)
        a0.set_xlim(C[:, 0].min(), C[:, 0].max())
        a0.set_title(f"t = {f['t']} s: streamwise velocity")
        circles = [Circle((x, y), 0.5 * dd) for x, y, dd, _ in cur]
        pc = PatchCollection(circles, cmap="inferno_r", edgecolor="0.3", linewidth=0.2)
        pc.set_array(f["disp"])
        pc.set_clim(0, dispMax)
        a1.add_collection(pc)
        fly = f["flying"]
        if fly.any():
            a1.add_collection(PatchCollection([Circle((x, y), 0.5 * dd) for x, y, dd, _ in cur[fly]],
                                              facecolor="none", edgecolor="tab:cyan", linewidth=2.0))
        fig.colorbar(pc, ax=a1, label="grain displacement [d]", shrink=0.8)
        a1.set_xlim(*xlim)
        a1.set_ylim(0, top)
        a1.set_title(f"the heap: grains coloured by displacement, {fly.sum()} in flight (cyan rims), "
                     "bed patch (black), Ux", fontsize=10)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"flow-{f['t']}.png"), dpi=110)
        plt.close(fig)

    fig, (a0, a1) = plt.subplots(2, 1, figsize=(10, 6.5), sharex=True, gridspec_kw={"height_ratios": [2.5, 1]})
    for f in frames:
        line, = a0.plot(f["bx"], f["us"], lw=1, label=f"t = {f['t']} s")
        if f["gf"] is not None:
            gf = f["gf"]
            a0.plot(gf[:, 0], np.sign(-gf[:, 2]) * gf[:, 1], ".", ms=3, color=line.get_color())
        a1.plot(f["bx"], f["by"], lw=1, color=line.get_color())
    a0.axhline(0, color="k", lw=0.5)
    a0.set_ylabel("bed u* = sign(-tau_x) sqrt(|tau|) [m/s]")
    a0.legend(fontsize=8)
    a0.set_title("bed shear along the bed (lines: faces; dots: grains' u*)")
    a1.set_ylabel("bed y [m]")
    a1.set_xlabel("x [m]")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "bedShear.png"), dpi=110)
    plt.close(fig)

    plot_flux(case, out)


if __name__ == "__main__":
    main()
