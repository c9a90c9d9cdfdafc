#!/usr/bin/env python3
"""Checks the progress lines of tests/progressLines/Allrun (format of
src/ddaFoam/output/progressLine.H):
    progress: <counter> <i> of <N>[ <unit>] (<percent> %)[, <details>], elapsed <E> s, ETA <R> s
Every line of each run parses; i follows the run's own sequence (time
steps, fluid steps, settling steps, sweep points 1..N in order, with the
parameters of the result table's rows); percent = 100 (i - i0)/(N - i0) to
its printed 0.1; elapsed never decreases; the ETA of the last line is 0.
    check.py WORK"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, coupling_table, finish  # noqa: E402

work = sys.argv[1]
LINE = re.compile(r"^progress: (\w+) (\S+) of (\S+)(?: (\S+))? \((\S+) %\)(?:, (.*?))?, "
                  r"elapsed (\S+) s, ETA (\S+) s$")


def lines(path):
    """(parsed lines, unparsed progress lines) of a log"""
    parsed, bad = [], []
    for l in open(path):
        l = l.rstrip("\n")
        if not l.startswith("progress:"):
            continue
        m = LINE.match(l)
        if not m:
            bad.append(l)
            continue
        counter, i, n, unit, pct, details, el, eta = m.groups()
        parsed.append(dict(counter=counter, i=float(i), n=float(n), unit=unit, pct=float(pct),
                           details=details or "", elapsed=float(el),
                           eta=None if eta == "?" else float(eta)))
    return parsed, bad


def common(name, path, i0, expected_i, counter, unit=None):
    """The checks every run shares; expected_i: the sequence of i"""
    p, bad = lines(path)
    if not p or bad:
        check(name, False, f"{len(p)} lines parse, {len(bad)} do not: {bad[:2]}")
        return []
    n = p[0]["n"]
    seq = [x["i"] for x in p]
    sameSeq = len(seq) == len(expected_i) and all(
        math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-12) for a, b in zip(seq, expected_i))
    pctOk = all(abs(x["pct"] - 100 * (x["i"] - i0) / (n - i0)) <= 0.05 + 1e-9 for x in p)
    elapsedOk = all(b["elapsed"] >= a["elapsed"] for a, b in zip(p, p[1:]))
    etaOk = all(x["eta"] is not None and x["eta"] >= 0 for x in p) and p[-1]["eta"] == 0
    formOk = all(x["counter"] == counter and x["unit"] == unit and x["n"] == n for x in p)
    check(name, sameSeq and pctOk and elapsedOk and etaOk and formOk,
          f"{len(p)} lines, {counter} {seq[0]:g} .. {seq[-1]:g} of {n:g} "
          f"{'as expected' if sameSeq else 'NOT as expected (' + str(seq[:4]) + ' ...)'}; "
          f"percent {'ok' if pctOk else 'WRONG'}; elapsed {p[0]['elapsed']:g} .. {p[-1]['elapsed']:g} s "
          f"{'non-decreasing' if elapsedOk else 'DECREASES'}; last ETA {p[-1]['eta']}")
    return p


# --- ddaSolver: a line per step, deltaT 2e-5; 0 -> 0.002, then 0.002 -> 0.004
c = os.path.join(work, "ddaSolver")
p = common("ddaSolver", os.path.join(c, "log.1"), 0.0, [k * 2e-5 for k in range(1, 101)], "time", "s")
check("ddaSolverRate", len(p) == 100 and all(re.fullmatch(r"\S+ disc-steps/s", x["details"])
                                               and float(x["details"].split()[0]) >= 0 for x in p),
      "details are the disc-steps/s since the last line")
common("ddaSolverContinued", os.path.join(c, "log.2"), 0.002,
       [0.002 + k * 2e-5 for k in range(1, 101)], "time", "s")

# --- ddaPisoFoam: a line per fluid step (deltaT 5e-4), sub-steps as in coupling.dat
c = os.path.join(work, "ddaPisoFoam")
p = common("ddaPisoFoam", os.path.join(c, "log"), 0.0, [k * 5e-4 for k in range(1, 21)], "time", "s")
rows = coupling_table(c)
det = [re.fullmatch(r"fluid step (\d+), (\d+) sub-steps, (\S+) disc-steps/s", x["details"]) for x in p]
ok = len(p) == len(rows) == 20 and all(det) and all(
    int(m.group(1)) == k + 1 and int(m.group(2)) == int(r["substeps"]) for k, (m, r) in enumerate(zip(det, rows)))
check("ddaPisoFoamDetails", ok, f"fluid step 1..{len(p)}, sub-steps per step as coupling.dat's "
      f"({int(rows[0]['substeps']) if rows else '?'} each)")

# --- createLandform: every 1000 steps and the last, settling then the rest window
c = os.path.join(work, "createLandform")
log = open(os.path.join(c, "log")).read()
total = int(re.search(r"= (\d+) steps", log).group(1))
expect = list(range(1000, total, 1000)) + [total]
p = common("createLandform", os.path.join(c, "log"), 0.0, [float(k) for k in expect], "step")
phases = [x["details"].split(",")[0] for x in p]
firstRest = phases.index("rest window") if "rest window" in phases else len(phases)
check("createLandformPhases", 0 < firstRest < len(phases)
      and all(ph == "settling" for ph in phases[:firstRest])
      and all(ph == "rest window" for ph in phases[firstRest:]),
      f"{firstRest} lines settling, then {len(phases) - firstRest} of the rest window, of {total} steps")


def table(path):
    return [l.split() for l in open(path) if l.strip() and not l.startswith("#")]


def sweep(name, log, n, params, expected_params):
    p = common(name, log, 0.0, [float(k) for k in range(1, n + 1)], "point")
    got = [x["details"] for x in p]
    check(name + "Rows", got == expected_params,
          f"the points' parameters in the table's order: {got[0] if got else '-'} .. {got[-1] if got else '-'}")


# --- shieldsCurve: 3 sizes
c = os.path.join(work, "shieldsCurve")
t = table(os.path.join(c, "postProcessing", "shieldsCurve", "0", "shieldsCurve.dat"))
sweep("shieldsCurve", os.path.join(c, "log"), 3, None, [f"d {float(r[0]):g} m" for r in t])

# --- angularShieldsCurve: square and hexagon
c = os.path.join(work, "angularShieldsCurve")
t = table(os.path.join(c, "postProcessing", "angularShields", "0", "angularShields.dat"))
sweep("angularShieldsCurve", os.path.join(c, "log"), 2, None,
      [f"shape {r[0]}, d {float(r[1]):g} m" for r in t])

# --- landformShields: 2 x 3 points on 2 threads: alpha outer as given, d increasing
c = os.path.join(work, "landformShields")
t = table(os.path.join(c, "postProcessing", "landformShields", "0", "landformShields.dat"))
order = [(float(r[0]), float(r[1])) for r in t]
check("landformShieldsTable", order == [(a, d) for a in (20, 15) for d in (3e-4, 1e-3, 2e-3)],
      f"{len(order)} rows, alpha outer as given, d increasing")
sweep("landformShields", os.path.join(c, "log"), 6, None,
      [f"alpha {a:g} deg, d {d:g} m" for a, d in order])
# each row printed just before its progress line
log = [l.rstrip("\n") for l in open(os.path.join(c, "log"))]
pairs = [(log[k - 1], l) for k, l in enumerate(log) if l.startswith("progress:")]
rowOk = all(re.match(r"\s+alpha\s+(\S+) d (\S+)", r)
            and float(re.match(r"\s+alpha\s+(\S+) d (\S+)", r).group(1)) == a
            and float(re.match(r"\s+alpha\s+(\S+) d (\S+)", r).group(2)) == d
            for (r, _), (a, d) in zip(pairs, order)) and len(pairs) == 6
check("landformShieldsRowsInOrder", rowOk, "each printed row, in the sweep's order, right before its line")

finish()
