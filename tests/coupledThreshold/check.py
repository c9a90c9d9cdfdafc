#!/usr/bin/env python3
"""check.py CASE1 CASE2: the row of coupledThreshold.py against its run's own
files, recomputed here without the driver's code, and the two runs equal.

- N_c from docs/landform.md's formula: q*_c T L sqrt((s-1) g d)/d^2 -> 1 grain;
- the onset: the first step of sedimentFlux.dat at which the gate crossings
  within the window T reach N_c; t_onset of the row;
- the bracket: theta(t) = u*_0^2/((s-1) g d), u*_0 from the probed wall shear
  of the reference faces (area-weighted, the areas of the spin-up's
  bedShear.csv); theta_hi is the largest theta over the onset's window,
  theta_lo the smallest over the window before it, and theta lies inside;
  a 10 %-wide bracket (the ramp's +10 % of theta per window);
- the gates against the grains: at every write time before the first crossing
  no free grain has moved 0.25 d along x (the gates are 0.25 d from every
  lattice column), at the snapshot after the onset one has;
- the flow written at the snapshot has the mean velocity of
  rampedMeanVelocityForce's table at that time;
- run 2's row equals run 1's but for the CPU columns.
"""
import csv
import math
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import ddatest  # noqa: E402

S, G, NU = 2.65, 9.81, 1e-6
WINDOW, THRESHOLD, REFERENCE, NBASE, RATE = 5.0, 1e-3, (-45.0, -20.0), 21, 0.1


def check(ok, what):
    ddatest.check("coupledThreshold", ok, what)


def rows_of(path):
    names, rows = None, []
    for line in open(path):
        if line.startswith("#"):
            names = names or line[1:].split()
            continue
        rows.append(line.split())
    return names, rows


def table(path):
    names, rows = rows_of(path)
    return names, [[float(v) for v in r] for r in rows]


def internal(path, vector=False):
    """internalField of an ascii field: floats, or tuples for a vector field."""
    text = open(path).read()
    m = re.compile(r"nonuniform\s+List<\w+>\s*(\d+)\s*\(").search(text, text.index("internalField"))
    n, body = int(m.group(1)), text[m.end():]
    if not vector:
        return [float(v) for v in body[:body.index(")")].split()[:n]]
    return [tuple(float(v) for v in t.split()) for t in re.findall(r"\(([^()]*)\)", body[:body.index("\n)")])[:n]]


def main(case1, case2):
    out = os.path.join(case1, "postProcessing", "coupledThreshold", "0")
    names, rows = rows_of(os.path.join(out, "coupledThreshold.dat"))
    check(len(rows) == 1, "one row (%d)" % len(rows))
    row = dict(zip(names, (float(v) for v in rows[0])))
    d = row["d"]
    tg = math.sqrt(d / ((S - 1) / S * G))
    T = WINDOW * tg

    n_c = max(1, math.ceil(THRESHOLD * T * NBASE * d * math.sqrt((S - 1) * G * d) / d ** 2))
    check(n_c == 1 and row["N_c"] == n_c, "N_c = %d grain (row %g)" % (n_c, row["N_c"]))

    snap = os.path.join(out, "snapshots", "alpha20_d0.001.csv")
    head = open(snap).readline()
    run = os.path.join(case1, re.search(r"run (\S+);", head).group(1))
    t_snap = re.search(r"t_snapshot (\S+)", head).group(1)
    times = sorted((float(n), n) for n in os.listdir(run) if re.fullmatch(r"[0-9.e+-]+", n))
    t_s, t_s_name = times[0]

    # the onset, from the gate counts
    fn, flux = table(os.path.join(run, "postProcessing", "ddaCoupling", t_s_name, "sedimentFlux.dat"))
    idx = [i for i, n in enumerate(fn) if n.startswith("N_")]
    gates = [float(fn[i][2:]) for i in idx]
    check(len(gates) >= 2 * (NBASE - 1) - 4, "%d gates over the heap" % len(gates))
    on = None
    for i, r in enumerate(flux):
        past = [q for q in flux[:i] if q[0] <= r[0] - T + 1e-12 * T]
        base = past[-1] if past else [0.0] * len(r)
        if sum(abs(r[k] - base[k]) for k in idx) >= n_c:
            on = i
            break
    check(on is not None, "a gate crossing in the run")
    t_on = flux[on][0]
    check(abs((t_on - t_s) - row["t_onset"]) < 1e-9, "t_onset %.6g s = the first step with %d crossing(s)"
          " in T (%.6g s)" % (row["t_onset"], n_c, t_on - t_s))

    # theta(t) from the probes of the reference faces
    heap = os.path.join(os.path.dirname(run), "heap")
    spin = sorted((float(n), n) for n in os.listdir(heap) if re.fullmatch(r"[0-9.e+-]+", n))[-1][1]
    faces = [r for r in csv.DictReader(open(os.path.join(heap, spin, "bedShear.csv")))
             if REFERENCE[0] * d <= float(r["x"]) <= REFERENCE[1] * d]
    areas = [float(r["area"]) for r in faces]
    theta = {}
    for line in open(os.path.join(run, "postProcessing", "referenceShear", t_s_name, "wallShearStress")):
        if line.startswith("#"):
            continue
        vecs = re.findall(r"\(([^()]*)\)", line)
        tau = sum(a * math.sqrt(sum(float(v) ** 2 for v in vec.split())) for a, vec in zip(areas, vecs))
        theta[float(line.split()[0])] = tau / sum(areas) / ((S - 1) * G * d)
    t_prev = flux[on - 1][0]
    hi = max(v for t, v in theta.items() if t_on - T < t <= t_on + 1e-12)
    lo = min(v for t, v in theta.items() if t_prev - T - 1e-12 <= t <= t_prev + 1e-12)
    check(abs(hi - row["theta_hi"]) <= 1e-9 * hi and abs(lo - row["theta_lo"]) <= 1e-9 * lo,
          "bracket [%.6g, %.6g] recomputed from the probes (row [%.6g, %.6g])"
          % (lo, hi, row["theta_lo"], row["theta_hi"]))
    check(row["theta_lo"] < row["theta"] < row["theta_hi"]
          and abs(row["theta"] - 0.5 * (lo + hi)) <= 1e-9 * row["theta"],
          "theta %.6g inside the bracket, its middle" % row["theta"])
    width = (hi - lo) / row["theta"]
    check(0 < width <= RATE, "bracket %.3f wide <= %.2f (the ramp's growth per window)" % (width, RATE))
    check(abs(row["Re_star"] - math.sqrt(row["theta"] * (S - 1) * G * d) * d / NU) < 1e-6 * row["Re_star"],
          "Re* %.4g = u*_0 d/nu" % row["Re_star"])

    # the gates against the grains
    start = {r["id"]: r for r in csv.DictReader(open(os.path.join(os.path.dirname(run), "discs.free.csv")))}

    def max_dx(name):
        now = {r["id"]: r for r in csv.DictReader(open(os.path.join(run, name, "discs.csv")))}
        return max(abs(float(now[i]["x"]) - float(a["x"])) / d for i, a in start.items() if a["fixed"] == "0")

    first_cross = next(r[0] for r in flux if any(r[k] != 0 for k in idx))
    before = [n for t, n in times[1:] if t < first_cross and os.path.exists(os.path.join(run, n, "discs.csv"))]
    worst = max(max_dx(n) for n in before) if before else 0.0
    check(before and worst < 0.25, "%d write times before the first crossing: every free grain within %.3f d"
          " (< 0.25 d) along x" % (len(before), worst))
    at = max_dx(t_snap)
    check(at >= 0.25, "at the snapshot after the onset a grain has moved %.3f d >= 0.25 d along x" % at)

    # rampedMeanVelocityForce: the written flow's mean velocity is Ubar scale(t)
    fvo = open(os.path.join(run, "system", "fvOptions")).read()
    ubar0 = float(re.search(r"Ubar \(([^ ]+) 0 0\)", fvo).group(1))
    tab = [tuple(map(float, p.split())) for p in re.findall(r"\(([-0-9.e+]+ [-0-9.e+]+)\)",
                                                          fvo[fvo.index("scale"):])]
    t_w = float(t_snap)
    k = next(i for i in range(1, len(tab)) if tab[i][0] >= t_w)
    (ta, fa), (tb, fb) = tab[k - 1], tab[k]
    target = ubar0 * (fa + (fb - fa) * (t_w - ta) / (tb - ta))
    subprocess.run(["postProcess", "-func", "writeCellVolumes", "-time", t_snap, "-case", run],
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
    vol = internal(os.path.join(run, t_snap, "V"))
    ux = [u[0] for u in internal(os.path.join(run, t_snap, "U"), vector=True)]
    mean = sum(v * u for v, u in zip(vol, ux)) / sum(vol)
    check(abs(mean - target) <= 1e-8 * target, "mean Ux %.10g m/s at %s s = Ubar scale(t) %.10g m/s"
          " (the table of rampedMeanVelocityForce, %.2f x the start)" % (mean, t_snap, target, target / ubar0))

    # determinism
    names2, rows2 = rows_of(os.path.join(case2, "postProcessing", "coupledThreshold", "0", "coupledThreshold.dat"))
    keep = [i for i, n in enumerate(names) if not n.startswith("cpu")]
    diff = [names[i] for i in keep if rows[0][i] != rows2[0][i]]
    check(names == names2 and not diff, "the rerun's row is identical but for cpu_s (%d columns; differ: %s)"
          % (len(keep), diff or "none"))
    return 1 if ddatest.failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
