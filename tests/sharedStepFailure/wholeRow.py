#!/usr/bin/env python3
"""energy.dat of a run stopped by a failed step ends in a whole row: as many
numbers as the header names, every one finite.
    wholeRow.py NAME ENERGY_DAT"""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, finish  # noqa: E402

name, path = sys.argv[1:3]
try:
    lines = [l for l in open(path).read().split("\n")]
    ended = lines[-1] == ""          # the last row ends with its newline
    names = next(l for l in lines if l.startswith("#")).lstrip("#").split()
    rows = [l.split() for l in lines if l.strip() and not l.startswith("#")]
    last = rows[-1]
    finite = all(math.isfinite(float(w)) for r in rows for w in r)
    check(f"energyWholeRow[{name}]", ended and len(last) == len(names) and finite,
          f"{len(rows)} rows, the last of {len(last)} numbers ({len(names)} named) at"
          f" {last[0]} s, newline-ended: {ended}, all finite: {finite}")
except (OSError, StopIteration, IndexError, ValueError) as e:
    check(f"energyWholeRow[{name}]", False, f"unreadable: {e}")
finish()
