#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
# Runs under $DDAFOAM_PYTHON (etc/bashrc: a python3 with numpy and matplotlib), not
# whichever python3 comes first on PATH.
"""Error against run time of shieldsCurve ("Accuracy and error against run time").

    accuracyStudy.py [OUTDIR]

Runs shieldsCurve (etc/bashrc sourced) on copies of this case at three grain
sizes, d = 1e-5, 1e-3 and 1e-2 m (Re* 0.03, 21, 770: Stokes, laminar with
lift, turbulent), varying one setting at a time from the defaults:
motionTolerance, window, knScaled, stepsPerContactTime, relativeWidth, the
integrator, and the paper's ramp (deltaUStar) against bisection. For each
variant: the largest deviation of theta from Ling's analytic rolling limit
theta_L over the sizes, the widest bracket (theta_hi - theta_lo)/theta, whether
every bracket holds theta_L (within the penalty margin 3.08/knScaled, derived in
tests/shieldsCurve/check.py), the DDA runs and the CPU seconds.
Writes OUTDIR/study.dat and OUTDIR/study.png (default
postProcessing/shieldsCurve/study next to this script). 6 CPU s.

The defaults (system/shieldsCurveDict), and why:
  window 20 t_g        the detection bias 2 tol/(c N^2) is converged (window 10
                       is within 1e-4, 5 is 0.2 % high, 2 is 2 % high);
  motionTolerance 0.02 no effect between 0.005 and 0.1 once the window is long;
  knScaled 1e4         penalty shift 2e-5 relative at 25000 steps per run
                       (1e3: 6e-4, cheaper by sqrt 10);
  stepsPerContactTime 20  no effect from 8 to 40 (the runs are quasi-static);
                       20 keeps a margin for the rolling-out dynamics;
  relativeWidth 0.002  13 runs per size, 0.03 s: the issue's 0.5 % with room;
  bisection            ramp needs (1 - start)/deltaUStar runs for the same width.
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
outDir = sys.argv[1] if len(sys.argv) > 1 else \
    os.path.join(here, "postProcessing", "shieldsCurve", "study")
SIZES = "d (1e-5 1e-3 1e-2);"
DEFAULT_KN = 1e4

# (name, setting varied, value shown, edits of shieldsCurveDict, edits of ddaProperties)
VARIANTS = [("defaults", "defaults", "", [], [])]
for v in ["0.005", "0.1"]:
    VARIANTS.append(("motionTolerance " + v, "motionTolerance", v,
                     [(r"^motionTolerance .*;", "motionTolerance %s;" % v)], []))
for v in ["2", "5", "10", "40"]:
    VARIANTS.append(("window " + v, "window", v, [(r"^window .*;", "window %s;" % v)], []))
for v in ["1e3", "1e5"]:
    VARIANTS.append(("knScaled " + v, "knScaled", v, [(r"^knScaled .*;", "knScaled %s;" % v)], []))
for v in ["10", "40"]:
    VARIANTS.append(("stepsPerContactTime " + v, "stepsPerContactTime", v,
                     [(r"^stepsPerContactTime .*;", "stepsPerContactTime %s;" % v)], []))
for v in ["0.02", "0.0002"]:
    VARIANTS.append(("relativeWidth " + v, "relativeWidth", v,
                     [(r"^relativeWidth .*;", "relativeWidth %s;" % v)], []))
for v in ["0.01", "0.001"]:
    VARIANTS.append(("ramp deltaUStar " + v, "ramp", v,
                     [(r"^search .*;", "search ramp;"), (r"^deltaUStar .*;", "deltaUStar %s;" % v)],
                     []))
VARIANTS.append(("energyConsistent", "integrator", "energyConsistent", [],
                 [(r"^integrator .*;", "integrator energyConsistent;")]))


def edit(path, edits):
    with open(path) as f:
        text = f.read()
    for pattern, repl in edits:
        text, n = re.subn(pattern, repl, text, count=1, flags=re.M)
        if n != 1:
            raise RuntimeError("%s: no match for %r" % (path, pattern))
    with open(path, "w") as f:
        f.write(text)


def readTable(path):
    with open(path) as f:
        lines = [l.split() for l in f if l.strip()]
    header = [l for l in lines if l[0] == "#"][0][1:]
    rows = []
    for l in lines:
        if l[0] != "#":
            row = {}
            for k, x in zip(header, l):
                try:
                    row[k] = float(x)
                except ValueError:
                    row[k] = x
            rows.append(row)
    return rows


work = tempfile.mkdtemp(prefix="ddafoam-shieldsStudy.")
results = []
try:
    for name, setting, value, dictEdits, propEdits in VARIANTS:
        case = os.path.join(work, re.sub(r"\W+", "_", name))
        shutil.copytree(here, case, ignore=shutil.ignore_patterns("postProcessing", "log.*"))
        edit(os.path.join(case, "system", "shieldsCurveDict"),
             [(r"^dMin .*;", SIZES), (r"^dMax .*;\n", ""), (r"^nD .*;\n", "")] + dictEdits)
        if propEdits:
            edit(os.path.join(case, "constant", "ddaProperties"), propEdits)
        t0 = time.time()
        p = subprocess.run(["shieldsCurve", "-case", case], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, universal_newlines=True)
        if p.returncode != 0:
            print(p.stdout[-3000:])
            raise SystemExit("accuracyStudy: shieldsCurve failed for variant '%s'" % name)
        rows = readTable(os.path.join(case, "postProcessing", "shieldsCurve", "0", "shieldsCurve.dat"))
        kn = float(value) if setting == "knScaled" else DEFAULT_KN
        margin = 3.08/kn
        dev = max(abs(r["theta"]/r["theta_ling_rolling"] - 1) for r in rows)
        width = max((r["theta_hi"] - r["theta_lo"])/r["theta"] for r in rows)
        inside = all(r["theta_lo"] <= r["theta_ling_rolling"] <= r["theta_hi"]*(1 + margin)
                     for r in rows)
        cpu = sum(r["cpu_s"] for r in rows)
        runs = int(sum(r["runs"] for r in rows))
        results.append((name, setting, dev, width, inside, runs, cpu))
        print("%-26s deviation %.2e  bracket %.2e  %s  %5d runs  %7.3f CPU s" % (
            name, dev, width, "bracket holds theta_L" if inside else "theta_L OUTSIDE", runs, cpu))
finally:
    shutil.rmtree(work, ignore_errors=True)

os.makedirs(outDir, exist_ok=True)
with open(os.path.join(outDir, "study.dat"), "w") as f:
    f.write("# variant max_deviation max_relative_width ling_in_bracket runs cpu_s"
            "   (sizes d = 1e-5 1e-3 1e-2 m; deviation = |theta/theta_ling_rolling - 1|)\n")
    for name, setting, dev, width, inside, runs, cpu in results:
        f.write("%-26s %.4e %.4e %s %d %.4f\n" % (name.replace(" ", "_"), dev, width,
                                                  "yes" if inside else "no", runs, cpu))

try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError:
    print("No matplotlib: study.dat only")
    raise SystemExit(0)

fig, axes = plt.subplots(1, 2, figsize=(12, 7))
markers = {"defaults": "*", "motionTolerance": "v", "window": "s", "knScaled": "D",
           "stepsPerContactTime": "^", "relativeWidth": "o", "ramp": "X", "integrator": "P"}
for ax, col, label in [(axes[0], 2, "largest $|\\theta/\\theta_L - 1|$ over the sizes"),
                       (axes[1], 3, "widest bracket $(\\theta_{hi} - \\theta_{lo})/\\theta$")]:
    for r in results:
        ax.loglog(r[6], max(r[col], 1e-7), markers.get(r[1], "o"), ms=12 if r[1] == "defaults" else 7,
                  mfc="none" if r[4] else "red", label=r[0] + ("" if r[4] else " (theta_L outside)"))
    ax.axhline(0.005, color="0.5", lw=0.8, ls="--")
    ax.text(ax.get_xlim()[0]*1.1, 0.0055, "issue's 0.5 %", fontsize=8, color="0.4")
    ax.set_xlabel("CPU seconds, 3 grain sizes")
    ax.set_ylabel(label)
    ax.grid(True, which="both", color="0.9")
axes[0].set_title("Deviation from Ling's analytic rolling limit (filled red: limit outside bracket)",
                  fontsize=9)
axes[1].set_title("Bracket width against run time: ramp (X) against bisection", fontsize=9)
handles, labels = axes[0].get_legend_handles_labels()
fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
fig.tight_layout(rect=(0, 0.17, 1, 1))
fig.savefig(os.path.join(outDir, "study.png"), dpi=130)
print("Wrote", os.path.join(outDir, "study.dat"), "and study.png")
