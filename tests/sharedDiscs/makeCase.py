#!/usr/bin/env python3
"""Turns a copy of tutorials/channel/singleGrain (after tests/common/coupledCase.py:
the lid at 4 times the threshold speed, a decomposeParDict of 2 ranks split at
x = L/2) into a wide periodic flat bed: N grains per row (d = 0.2 mm, the cyclic
channel N d long, CELLS per mm along x, default 20), a fixed bottom row and LAYERS loose
layers above it in the hollows of the one below (hexagonal, touching: gap 0), the
top layer's tops at the bed patch (y = 0) as the tutorial's loose grain; the
coupling's discDecomposition set to MODE.
    makeCase.py CASE N LAYERS MODE [CELLS]"""
import math
import os
import re
import sys

case, n, layers, mode = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
cellsPerMm = float(sys.argv[5]) if len(sys.argv) > 5 else 20.0
d = 2e-4
L = n * d
path = os.path.join(case, "system", "blockMeshDict")
text = open(path).read()
lmm = f"{L * 1e3:.10g}"
text = re.sub(r"\(0 0 0\) \(2 0 0\) \(2 0\.5 0\) \(0 0\.5 0\)",
              f"(0 0 0) ({lmm} 0 0) ({lmm} 0.5 0) (0 0.5 0)", text)
text = re.sub(r"\(0 0 0\.05\) \(2 0 0\.05\) \(2 0\.5 0\.05\) \(0 0\.5 0\.05\)",
              f"(0 0 0.05) ({lmm} 0 0.05) ({lmm} 0.5 0.05) (0 0.5 0.05)", text)
text = re.sub(r"\(40 20 1\)", f"({round(cellsPerMm * L * 1e3)} 20 1)", text)
assert lmm in text
open(path, "w").write(text)
h = math.sqrt(3) / 2 * d
rows = []
yTop = -0.5 * d
for j in range(layers + 1):            # j = 0: the fixed row at the bottom
    y = yTop - (layers - j) * h
    shift = 0.5 * d * ((layers - j) % 2)
    for i in range(n):
        rows.append((0.5 * d + i * d + shift, y, 1 if j == 0 else 0))
with open(os.path.join(case, "constant", "discs.csv"), "w") as f:
    f.write("x,y,d,fixed\n")
    for x, y, fixed in rows:
        f.write(f"{x % L!r},{y!r},{d!r},{fixed}\n")
path = os.path.join(case, "constant", "ddaProperties")
text = open(path).read()
text, k = re.subn(r"(substeps\s+auto;)", rf"\1\n    discDecomposition {mode};", text)
assert k == 1
open(path, "w").write(text)
