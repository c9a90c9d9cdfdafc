#!/usr/bin/env python3
"""Kicks the highest free grain of CASE/TIME/discs.csv upward at VY m/s (a
grain lifted off the crest), for the continuation run of tests/dune.
    kick.py CASE TIME VY"""
import csv
import os
import sys

case, time, vy = sys.argv[1], sys.argv[2], float(sys.argv[3])
path = os.path.join(case, time, "discs.csv")
rows = list(csv.DictReader(open(path)))
free = [r for r in rows if r["fixed"] in ("0", "false", "no")]
top = max(free, key=lambda r: float(r["y"]))
top["vy"] = repr(vy)
with open(path, "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0].keys()), lineterminator="\n")
    w.writeheader()
    w.writerows(rows)
print(top["id"])
