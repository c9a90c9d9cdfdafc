#!/usr/bin/env python3
"""Turns a copy of tutorials/channel/flatBed into a RAS (k-epsilon, wall
functions on bed and lid, Spalding for nut) run of 1 s (5 steps), written at its end, so that
the solver's wallShearStress can be compared with the function object's
under a turbulence model: k = 0.5, epsilon = 0.05 at the start give a
turbulent viscosity 0.45 m^2/s in the core, which flattens the profile and
raises the bed shear ~50 times over the laminar value;
nutUSpaldingWallFunction on the walls."""
import os
import re
import sys

case = sys.argv[1]
header = """FoamFile {{ version 2.0; format ascii; class volScalarField; object {name}; }}
dimensions {dims};
internalField uniform {value};
boundaryField
{{
    bed          {{ type {wall}; value uniform {value}; }}
    lid          {{ type {wall}; value uniform {value}; }}
    inlet        {{ type cyclic; }}
    outlet       {{ type cyclic; }}
    frontAndBack {{ type empty; }}
}}
"""
for name, dims, value, wall in (("k", "[0 2 -2 0 0 0 0]", "0.5", "kqRWallFunction"),
                                ("epsilon", "[0 2 -3 0 0 0 0]", "0.05", "epsilonWallFunction"),
                                ("nut", "[0 2 -1 0 0 0 0]", "0", "nutUSpaldingWallFunction")):
    with open(os.path.join(case, "0.orig", name), "w") as f:
        f.write(header.format(name=name, dims=dims, value=value, wall=wall))
with open(os.path.join(case, "constant", "turbulenceProperties"), "w") as f:
    f.write("FoamFile { version 2.0; format ascii; class dictionary; object turbulenceProperties; }\n"
            "simulationType RAS;\nRAS { RASModel kEpsilon; turbulence on; printCoeffs off; }\n")
path = os.path.join(case, "system", "fvSchemes")
text = open(path).read().replace("div(phi,U) Gauss upwind;",
                                 "div(phi,U) Gauss upwind; div(phi,k) Gauss upwind; div(phi,epsilon) Gauss upwind;")
open(path, "w").write(text)
path = os.path.join(case, "system", "fvSolution")
text = open(path).read().replace("solvers\n{", 'solvers\n{\n    "(k|epsilon)(Final)?" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-14; relTol 0; maxIter 200; }')
open(path, "w").write(text)
path = os.path.join(case, "system", "controlDict")
text = open(path).read()
for key, value in (("endTime", "1"), ("writeInterval", "1")):
    text = re.sub(rf"^{key}\s+[^;]*;", f"{key} {value};", text, flags=re.M)
open(path, "w").write(text)
