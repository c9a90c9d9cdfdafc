#!/usr/bin/env python3
"""Checks of the laminar channel: plane Poiseuille flow at Ubar = 1 m/s,
H = 1 m, nu = 0.01 m^2/s, 40 uniform cells across.

Analytic: u(y) = 6 Ubar y (H - y) / H^2, bed shear (kinematic) 6 nu Ubar / H,
and OpenFOAM's wallShearStress on the bed points against the flow (-x).
Discrete: the same finite-volume equations solved exactly here (uniform
cells, wall flux nu u_1 / (dy/2), mean velocity held at Ubar), which the
solver's converged result must match to solver tolerance."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, finish  # noqa: E402

case = sys.argv[1]
H, Ubar, nu, n = 1.0, 1.0, 0.01, 40
dy = H / n

# --- exact discrete solution of nu u'' + G = 0 on the FV mesh
A = np.zeros((n, n))
for i in range(n):
    for j, c in ((i - 1, 1.0), (i + 1, 1.0)):
        if 0 <= j < n:
            A[i, j] += nu / dy
            A[i, i] -= nu / dy
        else:                           # wall face at half a cell
            A[i, i] -= nu / (dy / 2)
u1 = np.linalg.solve(A, -np.ones(n) * dy)   # G = 1
u = u1 * Ubar / u1.mean()
tauDiscrete = nu * u[0] / (dy / 2)
tauExact = 6 * nu * Ubar / H

# --- wall shear stress from the function object (last write time)
rows = [l.split() for l in open(os.path.join(case, "postProcessing/wallShearStress/0/wallShearStress.dat"))
        if not l.startswith("#")]
bed = [r for r in rows if r[1] == "bed"][-1]
tauMin = float(bed[2].strip("("))
tauMax = float(bed[5].strip("("))
check("bedShearUniform", abs(tauMax - tauMin) < 1e-9 * abs(tauExact), f"min {tauMin:.10g} max {tauMax:.10g}")
check("bedShearSignAgainstFlow", tauMin < 0, f"tau_x = {tauMin:.6g} (wall on fluid, -x)")
check("bedShearDiscreteExact", abs(-tauMin - tauDiscrete) < 1e-6 * tauExact,
      f"{-tauMin:.10g} vs discrete {tauDiscrete:.10g}")
# First-order wall gradient: error bounded by dy/(2H) of the exact value.
check("bedShearAnalytic", abs(-tauMin - tauExact) < dy / (2 * H) * tauExact,
      f"{-tauMin:.6g} vs 6 nu Ubar/H = {tauExact:.6g} (rel {abs(-tauMin - tauExact)/tauExact:.2e})")

# --- velocity probes: centre cell (y = 0.4875) and wall cell (y = 0.0125)
last = [l.split() for l in open(os.path.join(case, "postProcessing/probes/0/U")) if not l.startswith("#")][-1]
uc, uw = float(last[1].strip("(")), float(last[4].strip("("))
ic, iw = n // 2 - 1, 0
check("centreVelocityDiscreteExact", abs(uc - u[ic]) < 1e-6, f"{uc:.10g} vs {u[ic]:.10g}")
check("wallCellVelocityDiscreteExact", abs(uw - u[iw]) < 1e-6, f"{uw:.10g} vs {u[iw]:.10g}")
yc = (ic + 0.5) * dy
check("centreVelocityAnalytic", abs(uc - 6 * Ubar * yc * (H - yc)) < 0.01 * Ubar,
      f"{uc:.6g} vs {6*Ubar*yc*(H-yc):.6g}")
finish()
