#!/usr/bin/env python3
"""Turns a copy of tutorials/channel/flatBed into the bedMapping case: a lid
speed varying along x (40 lid faces of 0.25 mm, L = 10 mm), a mixed bed of
fixed grains below y = 0, and a short run (5 s, written at its end). The
channel is cyclic, so is the disc scene: the grains' centres are kept in
[0, L), and grains near one end reach over the other."""
import math
import os
import random
import re
import sys

case = sys.argv[1]
L, n = 0.01, 40

# --- lid: U(x) = 0.01 (0.3 + sin(2 pi x/L)) at the face centres
vals = "\n".join(f"({0.01 * (0.3 + math.sin(2 * math.pi * (i + 0.5) * L / n / L)):.17g} 0 0)"
                 for i in range(n))
path = os.path.join(case, "0.orig", "U")
text = open(path).read()
text = re.sub(r"lid\s*\{[^}]*\}",
              "lid\n    {\n        type fixedValue;\n        value nonuniform List<vector> "
              f"{n}\n(\n{vals}\n);\n    }}", text)
open(path, "w").write(text)

# --- mixed bed: 2 layers of grains, d in [0.5, 1.5] mm, tops in [-0.4, 0] mm
rng = random.Random(5)
rows = []
x = 0.0
while x < L:
    d = rng.uniform(0.5e-3, 1.5e-3)
    top = -rng.uniform(0.0, 0.4e-3)
    rows.append(((x + 0.4 * d) % L, top - 0.5 * d, d))   # centres in the period [0, L)
    x += rng.uniform(0.3, 0.9) * d
for i in range(8):                                   # a lower layer, mostly buried
    d = 1.2e-3
    rows.append(((i + 0.5) * L / 8, -0.9e-3 - 0.5 * d, d))
with open(os.path.join(case, "constant", "discs.csv"), "w") as f:
    f.write("x,y,d\n")
    for r in rows:
        f.write("%.17g,%.17g,%.17g\n" % r)

# --- a short run; overlaps of this bed are not a concern (all fixed)
path = os.path.join(case, "system", "controlDict")
text = open(path).read()
for key, value in (("endTime", "5"), ("deltaT", "0.05"), ("writeInterval", "5")):
    text = re.sub(rf"^{key}\s+[^;]*;", f"{key} {value};", text, flags=re.M)
open(path, "w").write(text)
path = os.path.join(case, "constant", "ddaProperties")
text = open(path).read()
text = text.replace("discs           {", "maxInitialOverlap 1;\ndiscs           {")
open(path, "w").write(text)
print(f"{len(rows)} grains")
