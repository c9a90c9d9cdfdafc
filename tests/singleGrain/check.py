#!/usr/bin/env python3
"""Checks of the singleGrain tutorial: the loose grain starts to move at the
critical friction velocity of physics.md's rolling limit (the tutorial's
onset.py: u*_cr, and the onset as the first step with a displacement above
1 % of d), holds below it, and, once rolling, stays on the periodic row
(the channel and the disc scene are periodic): at every write time its
centre is inside the period and not below the hollows of the fixed row."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..",
                                "tutorials", "channel", "singleGrain"))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
import onset  # noqa: E402
from foamio import read_csv  # noqa: E402
from ddatest import check, coupling_table, finish  # noqa: E402

case = sys.argv[1]
d, nu = onset.D, onset.NU
L = 2e-3
uCr = onset.critical_ustar()
rows = coupling_table(case)
uniform = max(abs(r["maxBedShear"] - r["meanBedShear"]) / r["meanBedShear"] for r in rows if r["time"] > 0.2)
check("uniformBedShear", uniform < 1e-9, f"max (max - mean)/mean bed shear {uniform:.1e} once developed (t > 0.2 s)")
start = next((r for r in rows if r["maxDisplacement"] > onset.MOVED * d), None)
if start is None:
    check("grainStarts", False, f"no motion up to u* = {rows[-1]['maxUStar']:.6g} ({rows[-1]['maxUStar'] / uCr:.4f} u*_cr)")
else:
    ratio = start["maxUStar"] / uCr
    check("grainStartsAtCriticalUStar", abs(ratio - 1) < 0.02,
          f"starts at t = {start['time']:g} s, u* = {start['maxUStar']:.6g} m/s = {ratio:.4f} u*_cr "
          f"(u*_cr = {uCr:.6g}, Re* = {uCr * d / nu:.3g})")
    below = [r for r in rows if r["maxUStar"] < 0.98 * uCr and r["time"] > 0.05]
    hold = max(r["maxDisplacement"] for r in below) / d if below else float("nan")
    check("grainHoldsBelow", below and hold < 0.01,
          f"largest displacement {hold:.2e} d over {len(below)} steps with u* < 0.98 u*_cr")
    dev = next(r for r in rows if r["time"] > 0.2)
    check("rampCrossesThreshold", dev["maxUStar"] < 0.98 * uCr and rows[-1]["maxUStar"] > 1.02 * uCr,
          f"u* from {dev['maxUStar'] / uCr:.3f} (t = {dev['time']:g} s) to {rows[-1]['maxUStar'] / uCr:.3f} u*_cr")
# on the periodic row: inside the period, never below the hollows (centre y -1e-4 m at rest)
writes = sorted((n for n in os.listdir(case) if n[0].isdigit() and os.path.isfile(os.path.join(case, n, "discs.csv"))),
                key=float)
grain = [read_csv(os.path.join(case, n, "discs.csv"))[-1] for n in writes]
lowest = min(g["y"] for g in grain)
check("grainStaysOnThePeriodicRow", len(grain) >= 10 and all(0 <= g["x"] < L for g in grain) and lowest > -1.05e-4,
      f"{len(grain)} write times: x in [0, L), lowest centre y = {lowest:.5g} m; "
      f"at t = {writes[-1]} x = {grain[-1]['x']:.5g} m, speed {grain[-1]['vx']:.3g} m/s")
log = open(os.path.join(case, "log.onset")).read() if os.path.isfile(os.path.join(case, "log.onset")) else ""
check("tutorialPrintsOnset", "u*/u*_cr" in log, log.strip().splitlines()[-1] if log.strip() else "no log.onset")
finish()
