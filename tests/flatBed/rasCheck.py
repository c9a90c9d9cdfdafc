#!/usr/bin/env python3
"""RAS variant of the flatBed check: the solver's bed wallShearStress against
the function object's on the same fields (pisoFoam -postProcess), to
round-off. The k-epsilon model must have changed the flow: the bed shear
is required to exceed 10 times the laminar Couette value nu U/H (the
turbulent viscosity flattens the core profile)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import patch_values  # noqa: E402
from ddatest import check, finish  # noqa: E402

case, fo, t = sys.argv[1], sys.argv[2], sys.argv[3]
solver = patch_values(os.path.join(case, t, "wallShearStress"), "bed", 40)
ref = patch_values(os.path.join(fo, t, "wallShearStress"), "bed", 40)
nut = patch_values(os.path.join(case, t, "nut"), "bed", 40)
scale = max(abs(s[0]) for s in solver)
err = max(max(abs(a - b) for a, b in zip(s, r)) for s, r in zip(solver, ref)) / scale
lam = 1e-6 * 0.01 / 0.005
ok = err < 1e-12 and scale > 10 * lam
check("bedShearFunctionObjectRAS", ok, f"k-epsilon, max |solver - FO| = {err:.1e} of "
      f"{scale:.4g} m^2/s^2 (nut on the bed up to {max(nut):.3g} m^2/s, nu 1e-6; laminar nu U/H {lam:.3g})")
finish()
