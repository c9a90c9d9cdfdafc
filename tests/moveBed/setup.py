#!/usr/bin/env python3
"""Adds moveBed to a copy of the coupled case (tests/common/coupledCase.py):
constant/dynamicMeshDict (dynamicMotionSolverFvMesh, displacementLaplacian),
0.orig/pointDisplacement (fixedValue on bed and lid), the cellDisplacement
solver, p solved to its tolerance in every corrector (relTol 0: with the
case's relTol 0.01 the serial and the decomposed DIC preconditioners stop
the first corrector at different solutions, 3.5e-6 d apart on the discs
at 0.035 s), and coupling { moveBed yes; meshQuality {...} }.
    setup.py CASE [diffusivity]
diffusivity of displacementLaplacian: "quadratic inverseFaceDistance (bed)"
(default, the recommended one: keeps the wall cells' shape and decomposes
exactly, docs/coupling.md) or e.g. "uniform"."""
import os
import re
import sys

case = sys.argv[1]
diffusivity = sys.argv[2] if len(sys.argv) > 2 else "quadratic inverseFaceDistance (bed)"
with open(os.path.join(case, "constant", "dynamicMeshDict"), "w") as f:
    f.write("""FoamFile { version 2.0; format ascii; class dictionary; object dynamicMeshDict; }
dynamicFvMesh       dynamicMotionSolverFvMesh;
motionSolverLibs    ("libfvMotionSolvers.so");
motionSolver        displacementLaplacian;
displacementLaplacianCoeffs { diffusivity %s; }
""" % diffusivity)
with open(os.path.join(case, "0.orig", "pointDisplacement"), "w") as f:
    f.write("""FoamFile { version 2.0; format ascii; class pointVectorField; object pointDisplacement; }
dimensions      [0 1 0 0 0 0 0];
internalField   uniform (0 0 0);
boundaryField
{
    bed          { type fixedValue; value uniform (0 0 0); }
    lid          { type fixedValue; value uniform (0 0 0); }
    inlet        { type cyclic; }
    outlet       { type cyclic; }
    frontAndBack { type empty; }
}
""")
path = os.path.join(case, "system", "fvSolution")
text = open(path).read().replace("solvers\n{", "solvers\n{\n    cellDisplacement { solver PCG; preconditioner DIC; tolerance 1e-13; relTol 0; }")
text, n = re.subn(r"(\n    p +\{[^}]*relTol) [0-9.eE+-]+;", r"\1 0;", text)
if n != 1:
    sys.exit(f"setup.py: no 'p {{ ... relTol ...; }}' entry in {path}")
open(path, "w").write(text)
path = os.path.join(case, "constant", "ddaProperties")
text = open(path).read().replace("    substeps    auto;", "    substeps    auto;\n    moveBed     yes;\n"
                                 "    meshQuality { minVolumeRatio 0.1; maxNonOrthogonality 75; }")
open(path, "w").write(text)
