#!/usr/bin/env python3
"""check.py SLIDE BALANCE PARALLEL WRAP: the checks of tests/sedimentFlux/Allrun.

SLIDE: the discs slide at constant speed (frictionless walls, fluid at rest),
so x_i(t) = x0_i + vx_i t (checked against discs.csv), and disc i crosses gate
g at t* = (g - x0_i)/vx_i: in the row of the step t_(k-1) < t* <= t_k, with
q_g = sign(vx_i) pi d_i^2/4 / deltaT there and 0 elsewhere; N_g and leftDomain
follow. PARALLEL: the same case on 2 ranks, the same file.
BALANCE: at every write time T, from T/discs.csv and constant/discs.csv
alone: the integrated flux through each gate (sum of q_g deltaT) equals the
area of the grains downstream of it at T less those at the start, N_g their
number; the grains out of the domain at T number leftDomain - returned, and
that equals the grains counted across the gates, N_(last) - N_(first).
WRAP: the box with cyclic ends, a periodic scene: the discs wrap at constant speed and each
pass of the seam is counted at both default gates, in the row of its known time.
"""
import csv
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, finish  # noqa: E402


def report(ok, name, text):
    check(name, ok, text)


def table(case):
    path = os.path.join(case, "postProcessing", "ddaCoupling", "0", "sedimentFlux.dat")
    if not os.path.isfile(path):
        report(False, "sedimentFluxFile", f"no {path}")
        finish()
    with open(path) as f:
        lines = f.readlines()
    names = lines[0][1:].split()
    rows = [[float(v) for v in l.split()] for l in lines if not l.startswith("#")]
    return names, rows, lines


def discs(path):
    with open(path) as f:
        return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(l for l in f if not l.startswith("#"))]


def area(d):
    return math.pi * d * d / 4


def writeTimes(case):
    return sorted((d for d in os.listdir(case) if re.fullmatch(r"[0-9.e-]+", d) and d != "0"
                   and os.path.isfile(os.path.join(case, d, "discs.csv"))), key=float)


def gatesOf(names):
    return [float(n[2:]) for n in names if n.startswith("q_")]


def checkSlide(case, parallel):
    names, rows, lines = table(case)
    col = {n: k for k, n in enumerate(names)}
    gates = gatesOf(names)
    start = discs(os.path.join(case, "constant", "discs.csv"))
    times = [r[col["time"]] for r in rows]
    dt = [r[col["deltaT"]] for r in rows]
    end = times[-1]

    # the premise: constant speeds
    worst = 0.0
    for t in writeTimes(case):
        for d0, d1 in zip(start, discs(os.path.join(case, t, "discs.csv"))):
            worst = max(worst, abs(d1["x"] - (d0["x"] + d0["vx"] * float(t))), abs(d1["vx"] - d0["vx"]))
    report(worst < 1e-12, "sedimentFluxSlideSpeeds",
           f"x = x0 + vx t and vx kept at every write time to {worst:.2g} (m, m/s)")

    # expected q per row and gate, N per row and gate, leftDomain per row
    expQ = [[0.0] * len(gates) for _ in rows]
    expN = [[0] * len(gates) for _ in rows]
    expLeft = [0] * len(rows)
    events = []
    for i, d0 in enumerate(start):
        for k, g in enumerate(gates):
            ts = (g - d0["x"]) / d0["vx"]
            if not (0 < ts <= end):
                continue
            j = next(j for j, t in enumerate(times) if t >= ts)
            assert j == 0 or times[j - 1] < ts
            sign = 1 if d0["vx"] > 0 else -1
            expQ[j][k] += sign * area(d0["d"]) / dt[j]
            for jj in range(j, len(rows)):
                expN[jj][k] += sign
            events.append((ts, i, g, times[j]))
        for j, t in enumerate(times):
            x = d0["x"] + d0["vx"] * t
            expLeft[j] += int(x < 0 or x > 0.02)     # the bed: x = 0 .. 20 mm
    qScale = max(area(d["d"]) for d in start) / min(dt)
    qNames = [n for n in names if n.startswith("q_")]
    worstQ = max(abs(rows[j][col[n]] - expQ[j][k]) for j in range(len(rows)) for k, n in enumerate(qNames))
    report(worstQ <= 1e-12 * qScale, "sedimentFluxSlideRows",
           f"{len(events)} crossings, each in the row of its known time "
           f"({', '.join('disc %d at %g m: t* = %.4g s, row %.3g s' % (i, g, ts, tr) for ts, i, g, tr in sorted(events))}), "
           f"q = +-pi d^2/4/deltaT there and 0 elsewhere: largest difference {worstQ / qScale:.2g} of A/deltaT")
    for k, n in enumerate(qNames):
        integral = sum(r[col[n]] * r[col["deltaT"]] for r in rows)
        expected = sum(expQ[j][k] * dt[j] for j in range(len(rows)))
        report(abs(integral - expected) <= 1e-12 * max(area(d["d"]) for d in start), "sedimentFluxSlideIntegral_" + n[2:],
               f"sum q deltaT = {integral:.17g} m^2, the areas that crossed {expected:.17g} m^2")
    nNames = [n for n in names if n.startswith("N_")]
    okN = all(rows[j][col[n]] == expN[j][k] for j in range(len(rows)) for k, n in enumerate(nNames))
    okLeft = all(rows[j][col["leftDomain"]] == expLeft[j] and rows[j][col["returned"]] == 0 for j in range(len(rows)))
    report(okN, "sedimentFluxSlideCounts", "N_<gate> the net counts of the known crossings in every row: " +
           " ".join("%s = %d" % (n, rows[-1][col[n]]) for n in nNames))
    log = open(os.path.join(case, "log.ddaPisoFoam")).read()
    warned = re.findall(r"Disc (\d+) left the domain at t = ([0-9.e-]+) s", log)
    outIds = sorted(i for i, d0 in enumerate(start) if not (0 <= d0["x"] + d0["vx"] * end <= 0.02))
    report(okLeft and sorted(int(i) for i, _ in warned) == outIds, "sedimentFluxSlideLeftDomain",
           f"leftDomain counts the discs past the bed's ends ({rows[-1][col['leftDomain']]:.0f} at the end), "
           f"one Warning each: {', '.join('disc %s at %s s' % w for w in warned)}")

    # 2 ranks: the same rows
    _, _, plines = table(parallel)
    report(plines == lines, "sedimentFluxParallel",
           f"2 ranks (the bed split between them) write the same sedimentFlux.dat ({len(lines)} lines)")


def checkBalance(case):
    names, rows, _ = table(case)
    col = {n: k for k, n in enumerate(names)}
    gates = gatesOf(names)
    start = discs(os.path.join(case, "constant", "discs.csv"))
    props = open(os.path.join(case, "constant", "ddaProperties")).read()
    wallY = [float(v) for v in re.findall(r"start \([^ ]+ ([^)]+)\); end \([^ ]+ ([^)]+)\)", props)[0]]
    floor = min(min(d["y"] - d["d"] / 2 for d in start), min(wallY), 0.0)   # the mesh is above y = 0
    report(gates == [0.0, 0.02], "sedimentFluxDefaultGates", f"no fluxGates: the bed's two ends, {gates} m")
    times = [r[col["time"]] for r in rows]
    qNames = [n for n in names if n.startswith("q_")]
    first, last = "N_" + qNames[0][2:], "N_" + qNames[-1][2:]
    cum = {n: 0.0 for n in qNames}
    integral = []
    for r in rows:
        for n in cum:
            cum[n] += r[col[n]] * r[col["deltaT"]]
        integral.append(dict(cum))
    maxArea = max(area(d["d"]) for d in start)
    worst, worstN, lines = 0.0, 0, []
    balanced = True
    for t in writeTimes(case):
        j = min(range(len(times)), key=lambda j: abs(times[j] - float(t)))
        now = discs(os.path.join(case, t, "discs.csv"))
        for g, name in zip(gates, qNames):
            dA = sum(area(d0["d"]) * ((d1["x"] >= g) - (d0["x"] >= g)) for d0, d1 in zip(start, now))
            dN = sum((d1["x"] >= g) - (d0["x"] >= g) for d0, d1 in zip(start, now))
            worst = max(worst, abs(integral[j][name] - dA))
            worstN = max(worstN, abs(rows[j][col["N_" + name[2:]]] - dN))
        out = sum(1 for d in now if d["x"] < 0 or d["x"] > 0.02 or d["y"] < floor)
        left, back = rows[j][col["leftDomain"]], rows[j][col["returned"]]
        across = rows[j][col[last]] - rows[j][col[first]]
        balanced = balanced and out == left - back == across
        lines.append(f"t = {t}: {out} out, left {left:.0f} - returned {back:.0f}, across {across:.0f}")
    report(worst <= 1e-12 * maxArea and worstN == 0, "sedimentFluxBalanceGates",
           f"at {len(lines)} write times sum q deltaT through each gate = the area of the grains that "
           f"crossed it, from discs.csv, to {worst / maxArea:.2g} of a grain; N_<gate> exact")
    log = open(os.path.join(case, "log.ddaPisoFoam")).read()
    nLeft = len(re.findall(r"left the domain at t", log))
    nBack = len(re.findall(r"came back into the domain at t", log))
    report(balanced and nLeft == rows[-1][col["leftDomain"]] and nBack == rows[-1][col["returned"]],
           "sedimentFluxBalanceLeftDomain",
           "grains out of the domain = leftDomain - returned = grains counted across the gates "
           f"(N_0.02 - N_0), one Warning per exit ({nLeft}) and return ({nBack}): " + "; ".join(lines))
    report(nLeft >= 3 and nBack >= 1 and "below the floor" not in log, "sedimentFluxBalanceExercised",
           f"the case has exits through both ends and returns ({nLeft} exits, {nBack} returns), none below the floor")


def checkWrap(case):
    """Cyclic ends: the scene is periodic with L = 20 mm; the default gates are both the seam.
    The discs touch the walls' ends at the seam (the walls span the period), which changes
    their speed by ~2e-6: the crossing times move by < 1e-6 s, far from the rows' ends."""
    names, rows, _ = table(case)
    col = {n: k for k, n in enumerate(names)}
    gates = gatesOf(names)
    L = 0.02
    start = discs(os.path.join(case, "constant", "discs.csv"))
    times = [r[col["time"]] for r in rows]
    end = times[-1]
    worst = 0.0
    for t in writeTimes(case):
        for d0, d1 in zip(start, discs(os.path.join(case, t, "discs.csv"))):
            x = (d0["x"] + d0["vx"] * float(t)) % L
            worst = max(worst, abs(d1["x"] - x))
    report(gates == [0.0, L] and worst < 1e-6, "sedimentFluxWrapPeriodic",
           f"default gates {gates} m, both the seam; every write time x = x0 + vx t wrapped into [0, L) to {worst:.2g} m")
    exp = [0.0] * len(rows)
    expN = [0] * len(rows)
    events = []
    for d0 in start:
        for k in range(1, 10):
            ts = (L - d0["x"]) / d0["vx"] + (k - 1) * L / d0["vx"] if d0["vx"] > 0 else (d0["x"] - (k - 1) * L) / -d0["vx"]
            if not (0 < ts <= end):
                break
            j = next(j for j, t in enumerate(times) if t >= ts)
            sign = 1 if d0["vx"] > 0 else -1
            exp[j] += sign * area(d0["d"]) / rows[j][col["deltaT"]]
            for jj in range(j, len(rows)):
                expN[jj] += sign
            events.append(f"t* = {ts:.4g} s, row {times[j]:.3g} s, {'+' if sign > 0 else '-'}")
    qScale = max(area(d["d"]) for d in start) / min(r[col["deltaT"]] for r in rows)
    worstQ = max(abs(r[col[n]] - e) for r, e in zip(rows, exp) for n in names if n.startswith("q_"))
    okN = all(r[col[n]] == e for r, e in zip(rows, expN) for n in names if n.startswith("N_"))
    okOut = all(r[col["leftDomain"]] == 0 and r[col["returned"]] == 0 for r in rows)
    report(worstQ <= 1e-12 * qScale and okN and okOut and len(events) == 2, "sedimentFluxWrapCrossings",
           f"{len(events)} seam crossings ({'; '.join(events)}), each +-pi d^2/4/deltaT in its row at both gates "
           f"(largest difference {worstQ / qScale:.2g} of A/deltaT), N exact, nothing left the domain")


checkSlide(sys.argv[1], sys.argv[3])
checkBalance(sys.argv[2])
checkWrap(sys.argv[4])
finish()
