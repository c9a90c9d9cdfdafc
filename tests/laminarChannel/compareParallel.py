#!/usr/bin/env python3
"""The laminar channel on 2 ranks against the serial run: the bed and top
wall shear stress of the wallShearStress function object and the probed
velocities at the last time, to solver tolerance (1e-8 relative)."""
import os, sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, finish  # noqa: E402

serial, par = sys.argv[1:3]

def last_rows(case, rel):
    rows = [l.split() for l in open(os.path.join(case, rel)) if not l.startswith("#")]
    return rows

def wss(case):
    rows = last_rows(case, "postProcessing/wallShearStress/0/wallShearStress.dat")
    return {r[1]: float(r[2].strip("(")) for r in rows[-2:]}

def probes(case):
    r = last_rows(case, "postProcessing/probes/0/U")[-1]
    return [float(r[1].strip("(")), float(r[4].strip("("))]

a, b = wss(serial), wss(par)
worst = max(abs(a[k] - b[k]) / abs(a[k]) for k in a)
pa, pb = probes(serial), probes(par)
worstU = max(abs(x - y) / abs(x) for x, y in zip(pa, pb))
ok = set(a) == set(b) == {"bed", "top"} and worst < 1e-8 and worstU < 1e-8
check("parallelEqualsSerial", ok, f"2 ranks, wall shear rel. diff {worst:.1e},"
      f" velocity rel. diff {worstU:.1e} (limit 1e-8)")
finish()
