#!/usr/bin/env python3
"""Independent check of the bed-shear mapping (Exposure.hpp, bedCoupling.H):
exposure by dense sampling of the upper envelope H(s) = max_i y_i +
sqrt(r_i^2 - (s - x_i)^2) (bed normal +y, t = +x), the weight of bed face f
for grain i the sampled length of [x0_f, x1_f] over grain i's exposed set
times A_f/(x1_f - x0_f), tau_i the weighted mean of the faces' wallShearStress
as written. The channel is cyclic and so is the bed coordinate: the
envelope is sampled over the period [0, L), each disc with its images at
x -+ L. The sampling step (L/2e6 = 5 nm) bounds the error: widths to
~1e-8 m, shears to ~1e-4 of max |tau|."""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import patch_values, read_csv  # noqa: E402
from ddatest import check, finish  # noqa: E402

case, latest = sys.argv[1], sys.argv[2]
L, nF, rho, nu = 0.01, 40, 1000.0, 1e-6
discs = read_csv(os.path.join(case, "constant", "discs.csv"))
tau = np.array(patch_values(os.path.join(case, latest, "wallShearStress"), "bed", nF))
grains = {int(g["id"]): g for g in read_csv(os.path.join(case, latest, "grainForces.csv"))}

# --- sampled envelope over the period, with the discs' periodic images
x = np.array([g["x"] for g in discs]); y = np.array([g["y"] for g in discs]); r = 0.5 * np.array([g["d"] for g in discs])
lo, hi = 0.0, L
N = 2_000_000
ds = (hi - lo) / N
s = lo + (np.arange(N) + 0.5) * ds
top = np.full(N, -np.inf); owner = np.full(N, -1)
for i in range(len(x)):
    for image in (x[i] - L, x[i], x[i] + L):
        q = r[i]**2 - (s - image)**2
        h = np.where(q > 0, y[i] + np.sqrt(np.maximum(q, 0)), -np.inf)
        better = h > top
        top[better] = h[better]; owner[better] = i
width = np.bincount(owner[owner >= 0], minlength=len(x)) * ds

# --- face weights: bed faces tile [0, L] in 40 equal spans
dx = L / nF
face = np.floor(s / dx).astype(int)
inside = (face >= 0) & (face < nF) & (owner >= 0)
W = np.zeros(len(x)); T = np.zeros((len(x), 3))
np.add.at(W, owner[inside], ds / dx)                 # A_f cancels (equal faces)
np.add.at(T, owner[inside], (ds / dx) * tau[face[inside]])
exposed = [i for i in range(len(x)) if W[i] > 0 and width[i] > 20 * ds]
tauMax = np.abs(tau[:, 0]).max()

check("knownShearIsNonUniform", tau[:, 0].min() < 0 < tau[:, 0].max(),
      f"bed tau_x from {tau[:, 0].min():.3g} to {tau[:, 0].max():.3g} m^2/s^2")
missing = [i for i in exposed if i not in grains]
extra = [i for i in grains if W[i] == 0 and width[i] > 20 * ds]
check("exposedGrainsFound", not missing and not extra and len(exposed) >= 10,
      f"{len(grains)} loaded, {len(exposed)} exposed by sampling (missing {missing}, extra {extra}); "
      f"{sum(1 for i in range(len(x)) if width[i] == 0)} buried of {len(x)}")
eW = max(abs(grains[i]["exposedWidth"] - width[i]) for i in exposed)
check("exposedWidths", eW < 5 * ds, f"max |width - sampled| = {eW:.2e} m (sampling step {ds:.1e} m)")
eT = max(max(abs(grains[i]["tauX"] - T[i, 0] / W[i]), abs(grains[i]["tauY"] - T[i, 1] / W[i])) for i in exposed)
check("areaWeightedShear", eT < 1e-4 * tauMax, f"max |tau_i - sampled mapping| = {eT:.2e} ({eT / tauMax:.1e} of max |tau|)")
eU = max(abs(g["uStar"] - math.sqrt(math.hypot(g["tauX"], g["tauY"], g["tauZ"]))) for g in grains.values())
check("frictionVelocity", eU < 1e-15, f"max |u* - sqrt|tau_i|| = {eU:.1e}")
sign = all((g["Fx"] > 0) == (g["tauX"] < 0) for g in grains.values() if abs(g["tauX"]) > 0)
nNeg = sum(1 for g in grains.values() if g["tauX"] > 0)
check("dragAlongTheFlow", sign and 0 < nNeg < len(grains),
      f"drag along -tau on all grains ({nNeg} with reversed flow)")
finish()
