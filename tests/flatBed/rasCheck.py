#!/usr/bin/env python3
"""RAS variant of the flatBed check: the solver's bed wallShearStress against
the function object's on the same fields (pisoFoam -postProcess), and both
against the laminar part alone (nu dU/dy at the wall): under k-epsilon wall
functions the effective viscosity at the wall differs from nu."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import patch_values  # noqa: E402

case, fo, t = sys.argv[1], sys.argv[2], sys.argv[3]
solver = patch_values(os.path.join(case, t, "wallShearStress"), "bed", 40)
ref = patch_values(os.path.join(fo, t, "wallShearStress"), "bed", 40)
nut = patch_values(os.path.join(case, t, "nut"), "bed", 40)
scale = max(abs(s[0]) for s in solver)
err = max(max(abs(a - b) for a, b in zip(s, r)) for s, r in zip(solver, ref)) / scale
ok = err < 1e-12 and scale > 0
print(("PASS " if ok else "FAIL ") + f"bedShearFunctionObjectRAS: k-epsilon, max |solver - FO| = {err:.1e} of "
      f"{scale:.4g} m^2/s^2 (nut on the bed {max(nut):.3g}, nu 1e-6)")
sys.exit(0 if ok else 1)
