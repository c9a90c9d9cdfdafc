#!/usr/bin/env python3
"""Turns a copy of tutorials/channel/flatBed (plane Couette flow, lid at
U = 0.01 m/s, H = 5 mm, 40 x 20 cells, nu = 1e-6, over a row of 10 fixed
1 mm grains whose tops are the bed patch y = 0) into the grains-in-flight
case: the flow starts at the analytic profile u = U y/H, with
  A: a neutrally buoyant grain (rho_s = rho_f = 1000), d = 1 mm, at rest at
     (2 mm, 3 mm), where the fluid moves at 6 mm/s;
  C: a neutrally buoyant grain, d = 0.5 mm, at rest at (1 mm, 1.1 mm);
  B: a heavy grain (rho_s = 2650), d = 0.2 mm, released at rest at
     (6 mm, 4.6 mm): it settles through the flow (crossing y = H/2, the cut
     of the 2-rank run) and lands on the fixed row at about 0.19 s;
  D: a neutrally buoyant grain, d = 1 mm, at rest at (12 mm, 3 mm): beyond
     the end of the channel, in flight and in no fluid cell;
  E: a neutrally buoyant grain, d = 0.5 mm, at rest at (8 mm, 2.5 mm): its
     centre on a face between two cells, and between the two ranks.
deltaT 1e-3 s to 0.4 s, written every 0.01 s; every solver converged (p
relTol 0), a decomposeParDict splitting the channel at y = H/2 (the cyclic
pair stays whole on each rank).
    setup.py CASE"""
import os
import re
import sys

case = sys.argv[1]
U, H, nx, ny, L = 0.01, 5e-3, 40, 20, 10e-3


def sub(path, pattern, repl):
    text = open(path).read()
    new, n = re.subn(pattern, repl, text, flags=re.M | re.S)
    if n == 0:
        sys.exit(f"setup.py: {pattern!r} not found in {path}")
    open(path, "w").write(new)


control = os.path.join(case, "system", "controlDict")
for key, value in (("deltaT", "1e-3"), ("endTime", "0.4"), ("writeInterval", "0.01")):
    sub(control, rf"^{key}\s+[^;]*;", f"{key} {value};")
sub(os.path.join(case, "system", "fvSolution"), r"relTol 0\.01;", "relTol 0;")

cells = "\n".join(f"({U * (j + 0.5) / ny:.17g} 0 0)" for j in range(ny) for i in range(nx))
sub(os.path.join(case, "0.orig", "U"), r"^internalField\s+[^;]*;",
    f"internalField nonuniform List<vector> {nx * ny}\n(\n{cells}\n);")

rows = ["x,y,d,rho,fixed"]
rows += [f"{(k + 0.5) * 1e-3:.6f},-0.000500,0.001000,2650,1" for k in range(10)]
rows += ["0.002000,0.003000,0.001000,1000,0",     # A
         "0.006000,0.004600,0.000200,2650,0",     # B
         "0.001000,0.001100,0.000500,1000,0",     # C
         "0.004500,0.006500,0.001000,1000,0",     # D: above the lid, outside the mesh (x within the period
                                                  # of the cyclic channel, above no other free grain)
         "0.008000,0.002500,0.000500,1000,0"]     # E
open(os.path.join(case, "constant", "discs.csv"), "w").write("\n".join(rows) + "\n")
props = os.path.join(case, "constant", "ddaProperties")
sub(props, r"discs\s*\{[^}]*\}", 'discs           { file "constant/discs.csv"; rho 2650; }')
sub(props, r"(substeps\s+auto;)", r"\1\n    flight      { liftOffHeight 0.5; liftOffTime 1e-3; }")

with open(os.path.join(case, "system", "decomposeParDict"), "w") as f:
    f.write("""FoamFile { version 2.0; format ascii; class dictionary; object decomposeParDict; }
numberOfSubdomains 2;
method          simple;
coeffs          { n (1 2 1); }
""")
