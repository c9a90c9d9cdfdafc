#!/usr/bin/env python3
"""Checks of the flatBed tutorial: plane Couette flow, lid speed U = 0.01 m/s,
H = 5 mm, nu = 1e-6 m^2/s, over a row of 10 fixed grains (d = 1 mm, tops on
the bed y = 0), 40 bed faces of 0.25 mm.

Analytic: the steady Couette profile is linear, which the finite-volume
equations hold exactly, so the bed shear is nu U/H = 2e-6 m^2/s^2 to
round-off; OpenFOAM's sign is the stress of the wall on the fluid, -x.
Every grain is exposed over its diameter and gets that shear: u* =
sqrt(2e-6), Re* = u* d/nu = 1.41 (laminar law, physics.md): drag
(3/2) pi rho tau d^2 along +x, lift (1/2) Re* rho tau d^2 along +y."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import patch_values, read_csv  # noqa: E402
from ddatest import check, finish  # noqa: E402

case, fo, latest = sys.argv[1], sys.argv[2], sys.argv[3]
U, H, nu, rho, d, nFaces = 0.01, 0.005, 1e-6, 1000.0, 1e-3, 40
tau = nu * U / H
solver = patch_values(os.path.join(case, latest, "wallShearStress"), "bed", nFaces)
ref = patch_values(os.path.join(fo, latest, "wallShearStress"), "bed", nFaces)
check("bedFaces", len(solver) == nFaces, f"{len(solver)} bed faces")

errX = max(abs(t[0] + tau) for t in solver) / tau
errYZ = max(max(abs(t[1]), abs(t[2])) for t in solver) / tau
check("bedShearAnalytic", errX < 1e-10 and errYZ < 1e-12,
      f"tau_x = {solver[0][0]:.16g} vs -nu U/H = {-tau:.6g}: max rel err {errX:.2e}, "
      f"tangential-normal parts {errYZ:.1e}")
errFO = max(max(abs(a - b) for a, b in zip(s, r)) for s, r in zip(solver, ref)) / tau
check("bedShearFunctionObject", errFO < 1e-12,
      f"max |solver - wallShearStress FO| = {errFO:.2e} of tau ({len(ref)} faces)")
written = [t for t in os.listdir(case) if os.path.isfile(os.path.join(case, t, "wallShearStress"))]
check("bedShearWrittenAtWriteTimes", sorted(written, key=float) == ["50", "100"], f"times {sorted(written, key=float)}")

grains = read_csv(os.path.join(case, latest, "grainForces.csv"))
uStar = math.sqrt(tau)
ReStar = uStar * d / nu
drag = 1.5 * math.pi * rho * tau * d**2
lift = 0.5 * ReStar * rho * tau * d**2
check("grainsExposed", len(grains) == 10 and all(abs(g["exposedWidth"] - d) < 1e-12 * d for g in grains),
      f"{len(grains)} grains, exposed widths {min(g['exposedWidth'] for g in grains):.15g}.."
      f"{max(g['exposedWidth'] for g in grains):.15g}")
eU = max(abs(g["uStar"] - uStar) for g in grains) / uStar
check("grainFrictionVelocity", eU < 1e-10, f"u* = {grains[0]['uStar']:.15g} vs sqrt(nu U/H) = {uStar:.15g} (rel {eU:.1e})")
eD = max(abs(g["Fx"] - drag) for g in grains) / drag
eL = max(abs(g["Fy"] - lift) for g in grains) / lift
check("grainDragLaminarLaw", eD < 1e-10, f"Fx = {grains[0]['Fx']:.10g} N vs (3/2) pi rho tau d^2 = {drag:.10g} (rel {eD:.1e})")
check("grainLiftLaminarLaw", eL < 1e-10, f"Fy = {grains[0]['Fy']:.10g} N vs Re*/2 rho tau d^2 = {lift:.10g} (rel {eL:.1e})")
discs = read_csv(os.path.join(case, latest, "discs.csv"))
moved = max(abs(g["x"] - (g["id"] + 0.5) * d) + abs(g["y"] + 0.5 * d) for g in discs)
check("fixedGrainsStay", moved < 1e-15, f"largest displacement {moved:.1e} m")
finish()
