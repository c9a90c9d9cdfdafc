#!/usr/bin/env python3
"""Tables and work-precision plots of workPrecision.sh.

    workPrecision.py results/workPrecision-<host>.txt results/

Reads the raw lines of workPrecisionBench ("case integrator dtOverCrit dt status guard cpu reps
e1 ..."), writes <raw without .txt>-tables.txt and one PNG per scene, workPrecision-<scene>.png:
error against CPU time, one curve per integrator, each point labelled with dt/dtCrit. Only the
runs that finished (status ok) are plotted; refused and failed runs are listed in the tables.
Errors of exactly 0 are drawn at the floor 1e-17 (marked in the table as 0). heapSettle's
explicit point at dt = 0.01 dtCrit is its reference (error 0 by construction) and not drawn.
"""
import sys
import os

import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

# scene -> (title, [(index of error, label)], [names of all errors])
SCENES = {
    "impact": ("frictionless elastic impact (2 discs, kn = 1e6)",
               [(2, "post-impact velocity error [m/s] (v0 = 1)"), (0, "|E_end - E0| / E0")],
               ["|dE_end|/E0", "max|dE|/E0", "max|v - v_exact|", "peak overlap rel. err"]),
    "slideRoll": ("sliding-to-rolling sphere (mu 0.5, v0 = 1 m/s)",
                  [(0, "rolling velocity rel. error"), (1, "|x(0.1 s) - x_exact| / d")],
                  ["v_roll rel err", "|x - x_exact|/d"]),
    "slope": ("sphere rolling down a 30 deg slope",
              [(0, "acceleration rel. error"), (1, "distance error / d")],
              ["accel rel err", "|dx - dx_exact|/d"]),
    "threshold": ("single-grain threshold (d = 1 mm, knScaled 1e4)",
                  [(0, "|theta - theta_Ling| / theta_Ling"), (1, "|theta - theta_penalty| / theta_penalty")],
                  ["vs Ling", "vs penalty angle", "theta", "runs"]),
    "heapRest": ("resting heap, 55 discs, settled (0.01 s)",
                 [(0, "largest displacement / d"), (2, "largest energy growth / scale")],
                 ["max disp/d", "KE_end/scale", "max growth/scale"]),
    "heapSettle": ("heap settling from gap 0, 55 discs (0.005 s)",
                   [(0, "distance from reference / settlement"), (1, "largest energy growth / scale")],
                   ["err/settlement", "max growth/scale", "KE_end/scale", "settlement/d"]),
}
STYLE = {"explicit": ("C0", "o", "explicit (safety 0.3, as shipped)"),
         "explicitSF1": ("C2", "s", "explicit, safety factor 1"),
         "energyConsistent": ("C3", "^", "energyConsistent")}
FLOOR = 1e-17


def parse(path):
    rows, msg = [], None
    for line in open(path):
        if line.startswith("# ") and rows and rows[-1]["status"] != "ok" and rows[-1]["message"] is None:
            rows[-1]["message"] = line[2:].strip()
            continue
        if line.startswith("#") or not line.strip():
            continue
        p = line.split()
        if len(p) < 8:
            continue
        rows.append({"case": p[0], "integ": p[1], "f": float(p[2]), "dt": float(p[3]),
                     "status": p[4], "guard": p[5], "cpu": float(p[6]), "reps": int(p[7]),
                     "err": [float(x) for x in p[8:]], "message": None})
    for r in rows:   # the single-grain set-up words its refusal differently
        if r["status"] == "failed" and r["message"] and "stable step" in r["message"]:
            r["status"] = "refused"
    return rows


def main():
    raw, outdir = sys.argv[1], sys.argv[2]
    rows = parse(raw)
    header = [l.rstrip() for l in open(raw) if l.startswith("# ") and ("load" in l or "host" in l or "library" in l or "cpu:" in l)]
    tables = os.path.splitext(raw)[0] + "-tables.txt"
    with open(tables, "w") as t:
        t.write("\n".join(header[:4]) + "\n")
        for scene, (title, plots, names) in SCENES.items():
            sel = [r for r in rows if r["case"] == scene]
            if not sel:
                continue
            t.write("\n## %s: %s\n" % (scene, title))
            t.write("%-16s %9s %11s %-18s %-20s %10s  %s\n" % ("integrator", "dt/dtCrit", "dt [s]", "status",
                    "default guard", "CPU [s]", "  ".join("%14s" % n for n in names)))
            for r in sel:
                errs = "  ".join("%14.3e" % e for e in r["err"]) if r["status"] == "ok" else ""
                t.write("%-16s %9g %11.3e %-18s %-20s %10.3e  %s\n" % (r["integ"], r["f"], r["dt"], r["status"],
                        r["guard"], r["cpu"], errs))
            for r in sel:
                if r["message"]:
                    t.write("  [%s %g] %s\n" % (r["integ"], r["f"], r["message"][:400]))
            fig, axes = plt.subplots(1, len(plots), figsize=(5.2*len(plots), 3.9))
            for ax, (k, label) in zip(np.atleast_1d(axes), plots):
                for integ, (col, mk, name) in STYLE.items():
                    pts = [r for r in sel if r["integ"] == integ and r["status"] == "ok" and len(r["err"]) > k
                           and not (scene == "heapSettle" and integ == "explicit" and r["f"] == 0.01)]
                    if not pts:
                        continue
                    x = [r["cpu"] for r in pts]
                    y = [max(r["err"][k], FLOOR) for r in pts]
                    ax.loglog(x, y, marker=mk, color=col, label=name)
                    for r, xi, yi in zip(pts, x, y):
                        ax.annotate("%g" % r["f"], (xi, yi), textcoords="offset points", xytext=(3, 3),
                                    fontsize=7, color=col)
                refused = sorted(set("%s %g" % (r["integ"], r["f"]) for r in sel
                                     if r["status"] != "ok" and r["integ"] != "explicitSF1" or
                                     (r["integ"] == "explicitSF1" and r["status"] not in ("ok", "refused"))))
                ax.set_xlabel("CPU time of the run [s] (best of %d)" % max(r["reps"] for r in sel))
                ax.set_ylabel(label)
                ax.grid(True, which="both", alpha=0.3)
            ax0 = np.atleast_1d(axes)[0]
            ax0.legend(fontsize=7, title="labels: dt / dt_crit", title_fontsize=7)
            notrun = ["%s %g: %s" % (r["integ"], r["f"], r["status"]) for r in sel if r["status"] != "ok"]
            fig.suptitle(title + ("\nnot plotted: " + ", ".join(notrun) if notrun else ""), fontsize=8)
            fig.tight_layout()
            fig.savefig(os.path.join(outdir, "workPrecision-%s.png" % scene), dpi=70)
            plt.close(fig)
    print("wrote", tables)


if __name__ == "__main__":
    main()
