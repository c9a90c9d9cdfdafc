#!/usr/bin/env python3
"""Compares two discs.csv files column by column: a restarted run against an
uninterrupted one must agree to round-off (1e-9 of the scale of each column).
The scene must also have moved (else the comparison proves nothing)."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, finish  # noqa: E402

name, full, split = sys.argv[1:4]
a = np.genfromtxt(full, delimiter=",", names=True)
b = np.genfromtxt(split, delimiter=",", names=True)
ok = a.shape == b.shape
worst = 0.0
for col in ("x", "y", "theta", "vx", "vy", "omega"):
    scale = max(np.abs(a[col]).max(), 1e-30)
    worst = max(worst, np.abs(a[col] - b[col]).max() / scale)
moved = np.abs(a["vx"]).max() + np.abs(a["vy"]).max() > 0
ok = ok and worst < 1e-9 and moved
check(f"restartEqualsUninterrupted[{name}]", ok,
      f"{len(a)} discs, largest relative difference {worst:.2e} (limit 1e-9)")
finish()
