#!/usr/bin/env python3
"""The last good states that the guard's stop wrote in a replicated and a
shared 2-rank run of the same case (tests/sharedGuard/Allrun):
    check.py NAME REPLICATED SHARED LASTGOOD_R LASTGOOD_S EXPECTED_TIME
discs.csv and contacts.csv equal to the bit, contacts.csv not empty;
ddaState.csv: time and steps equal, the cumulative dissipation and external
work, and energy.dat, to the bounds of tests/sharedDiscs (the shared budget
sums per rank, then over the ranks: round-off of the summation order)."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import read_csv  # noqa: E402
from ddatest import check, finish, read_table  # noqa: E402

name, rep, sha, goodR, goodS, expected = sys.argv[1:7]
tag = f"[{name}]"
check("lastGoodTime" + tag, os.path.basename(goodR) == os.path.basename(goodS) == expected,
      f"shared {os.path.basename(goodS)} s, replicated {os.path.basename(goodR)} s, expected {expected} s")


def raw(path):
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError:
        return None


for f in ("discs.csv", "contacts.csv"):
    a, b = raw(os.path.join(goodR, f)), raw(os.path.join(goodS, f))
    lines = b.count(b"\n") - 1 if b else 0
    check(f"{f}AsReplicated{tag}", a is not None and a == b and lines > 0,
          f"{lines} rows, {'identical to the bit' if a == b else 'different'}")

try:
    sr, ss = (read_csv(os.path.join(g, "ddaState.csv"))[0] for g in (goodR, goodS))
    same = all(sr[k] == ss[k] for k in ("time", "steps", "periodOrigin", "periodLength"))
    cum = max(abs(sr[k] - ss[k]) / max(abs(sr[k]), 1e-300)
              for k in ("dissipatedFriction", "dissipatedDamping", "externalWork"))
    check("ddaStateAsReplicated" + tag, same and cum < 1e-9,
          f"time {ss['time']} s, step {int(ss['steps'])} equal: {same}; dissipation and external"
          f" work {cum:.1e} of their values")
except (OSError, IndexError, KeyError) as e:
    check("ddaStateAsReplicated" + tag, False, f"unreadable: {e}")

# each rank's part of the last good state (its own World: owned + halo discs;
# the owned within 10 % of half, the halo, two bands of width W at the strip's
# edges with the default haloReach 1, 24-25 discs of the 300, at most 10 %):
# "[r] discDecomposition: rank r restores its part of the last good state at
# time t: H discs held, O owned, C contacts"; the owned parts tile the scene,
# each about half of it, the contacts of the parts make contacts.csv
try:
    with open(os.path.join(sha, "log.ddaPisoFoam")) as f:
        log = f.read()
    parts = {int(m.group(1)): (float(m.group(2)), int(m.group(3)), int(m.group(4)), int(m.group(5)))
             for m in re.finditer(r"rank (\d+) restores its part of the last good state at time (\S+):"
                                  r" (\d+) discs held, (\d+) owned, (\d+) contacts", log)}
    n = len(read_csv(os.path.join(goodS, "discs.csv")))
    nc = len(read_csv(os.path.join(goodS, "contacts.csv")))
    ok = (sorted(parts) == [0, 1] and sum(p[2] for p in parts.values()) == n
          and all(abs(p[2] - n / 2) <= 0.1 * n / 2 and 0 < p[1] - p[2] <= 0.1 * n
                  for p in parts.values())
          and sum(p[3] for p in parts.values()) == nc
          and all(abs(p[0] - float(os.path.basename(goodS))) < 1e-12 for p in parts.values()))
    check("lastGoodPerRank" + tag, ok,
          ", ".join(f"rank {r}: {p[1]} of {n} discs held ({p[2]} owned), {p[3]} contacts"
                    for r, p in sorted(parts.items())) + f"; contacts.csv {nc}")
except (OSError, IndexError) as e:
    check("lastGoodPerRank" + tag, False, f"unreadable: {e}")

er, es = (read_table(os.path.join(c, "postProcessing", "dda", "0", "energy.dat")) for c in (rep, sha))
rows = len(er) == len(es) > 0 and all(a["time"] == b["time"] for a, b in zip(er, es))


def largest(keys):
    return max((abs(a[k] - b[k]) / max(max(abs(x[k]) for x in er), 1e-300)
                for a, b in zip(er, es) for k in keys), default=float("inf"))


state = largest(("kinetic", "gravitational", "elasticNormal", "elasticTangential", "largestOverlapRatio"))
dis = largest(("dissipatedFriction", "dissipatedDamping", "externalWork"))
check("energyRowsAsReplicated" + tag, rows and state < 1e-10 and dis < 1e-9,
      f"{len(es)} rows (replicated {len(er)}) to {es[-1]['time'] if es else '-'} s; state terms"
      f" {state:.1e}, dissipation and external work {dis:.1e} of their largest")
finish()
