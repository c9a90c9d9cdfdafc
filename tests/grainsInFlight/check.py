#!/usr/bin/env python3
"""Checks of tests/grainsInFlight (setup.py describes the case).
    check.py SERIAL PARALLEL RESTART

The fluid velocity is the analytic Couette profile u = U y/H (the flow
starts on it and stays on it). Every reference number is computed here from
physics.md's Schiller-Naumann law, written independently of the solver:
F = (pi/8) C_d rho_f |w| w d^2, C_d = 24/Re_p (1 + 0.15 Re_p^0.687), 0.44
above Re_p = 1000, on the slip w = u - v of a sphere of mass rho_s pi d^3/6
(particleShape sphere; the solver's cylinder convention carries the same
force per unit volume, so these numbers hold for both shapes); buoyancy
(m - rho_f V) g.
  - A (d 1 mm), C and E (d 0.5 mm; E on the face between the ranks),
    neutrally buoyant, at rest at the start:
    their speed along the flow against the ODE m dv/dt = F(u_f - v)
    integrated here (RK4), at every write time, to 1e-4 of u_f; they stay
    at their height (no vertical force: weight = buoyancy) to 1e-12 m; at
    the end they move at the local fluid speed within 2 %.
  - B (d 0.2 mm, rho_s 2650) falls from rest: from 12 relaxation times on
    (0.05 s) and while its centre is above 1 mm, its vertical speed is the
    terminal speed w_t of the same law (bisection) within 2 %; it then
    lands on the fixed row (back in the bed: coupling.dat's inFlight goes
    from 5 to 4, its flightState row says 0).
  - D, in flight beyond the end of the channel, in no fluid cell: reported
    once (one warning naming disc 13), no fluid force (it stays at rest).
  - serial against 2 ranks (cut at y = H/2, B crosses it at ~0.1 s): every
    disc at every write time to 1e-10 of the smallest d, velocities to
    1e-9 of U.
  - RESTART, stopped at 0.1 s and continued: discs.csv and flightState.csv
    of every later write time identical to the serial run's, byte for byte.
"""
import csv
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, coupling_table, finish  # noqa: E402

serial, parallel, restart = sys.argv[1:4]
U, H, g, rhoF, nu = 0.01, 5e-3, 9.81, 1000.0, 1e-6
A, B, C, D, E = 10, 11, 12, 13, 14


def dragRate(d, w):
    """|F|/|w| of the sphere [N s/m] at slip speed w."""
    Re = w * d / nu
    if Re == 0:
        return 3 * math.pi * rhoF * nu * d
    Cd = 0.44 if Re > 1000 else 24 / Re * (1 + 0.15 * Re ** 0.687)
    return math.pi / 8 * Cd * rhoF * w * d * d


def mass(d, rho):
    return rho * math.pi * d ** 3 / 6


def relax(d, rho, uf, times, h=1e-5):
    """v(t) from rest under the drag toward uf (RK4 of step h)."""
    m = mass(d, rho)
    f = lambda v: dragRate(d, abs(uf - v)) * (uf - v) / m  # noqa: E731
    out, v, t = [], 0.0, 0.0
    for target in times:
        while t < target - 1e-12:
            s = min(h, target - t)
            k1 = f(v); k2 = f(v + 0.5 * s * k1); k3 = f(v + 0.5 * s * k2); k4 = f(v + s * k3)
            v += s * (k1 + 2 * k2 + 2 * k3 + k4) / 6
            t += s
        out.append(v)
    return out


def terminal(d, rho):
    W = (rho - rhoF) * g * math.pi * d ** 3 / 6
    lo, hi = 0.0, 10.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if dragRate(d, mid) * mid < W else (lo, mid)
    return 0.5 * (lo + hi)


def isTime(name):
    try:
        return float(name) > 0
    except ValueError:
        return False


def times(case):
    ts = [x for x in os.listdir(case) if isTime(x) and os.path.isfile(os.path.join(case, x, "discs.csv"))]
    return sorted(ts, key=float)


def discs(case, t):
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(os.path.join(case, t, "discs.csv")))]


ts = times(serial)
tf = [float(t) for t in ts]
states = {t: discs(serial, t) for t in ts}

# --- the neutrally buoyant grains ------------------------------------------------
for name, i in (("A", A), ("C", C), ("E", E)):
    d0 = states[ts[0]][i]
    y0 = {A: 3e-3, C: 1.1e-3, E: 2.5e-3}[i]
    uf = U * y0 / H
    ref = relax(d0["d"], d0["rho"], uf, tf)
    err = max(abs(states[t][i]["vx"] - v) for t, v in zip(ts, ref)) / uf
    dy = max(abs(states[t][i]["y"] - y0) for t in ts)
    check(f"neutralGrain{name}Trajectory", err < 1e-4 and dy < 1e-12,
          f"d = {d0['d'] * 1e3:g} mm at y = {y0 * 1e3:g} mm (u_f = {uf:g} m/s): speed against the "
          f"Schiller-Naumann ODE at {len(ts)} write times to {err:.1e} of u_f; height kept to {dy:.1e} m")
    vEnd = states[ts[-1]][i]["vx"]
    uEnd = U * states[ts[-1]][i]["y"] / H
    check(f"neutralGrain{name}ReachesFluidSpeed", abs(vEnd - uEnd) < 0.02 * uEnd,
          f"at {ts[-1]} s v = {vEnd:.7g} m/s against u_f = {uEnd:.7g} m/s ({abs(vEnd - uEnd) / uEnd:.2e} off)")

# --- the heavy grain ---------------------------------------------------------------
b0 = states[ts[0]][B]
wt = terminal(b0["d"], b0["rho"])
window = [t for t in ts if float(t) >= 0.05 - 1e-9 and states[t][B]["y"] > 1e-3]
errs = [abs(-states[t][B]["vy"] - wt) / wt for t in window]
check("heavyGrainTerminalSpeed", len(window) >= 5 and max(errs) < 0.02,
      f"d = {b0['d'] * 1e3:g} mm, rho_s {b0['rho']:g}: w_t = {wt:.7g} m/s (Re_p {wt * b0['d'] / nu:.3g}); "
      f"-vy at {len(window)} write times from {window[0] if window else '-'} to "
      f"{window[-1] if window else '-'} s within {max(errs or [1]):.2e} of it")
rows = coupling_table(serial)
header = list(rows[0]) if rows else []
inFlight = [int(r.get("inFlight", 0)) for r in rows]
land = next((r["time"] for r, n in zip(rows, inFlight) if n == 4), None)
state = list(csv.DictReader(open(os.path.join(serial, ts[-1], "flightState.csv"))))
log = open(os.path.join(serial, "log.ddaPisoFoam")).read()
check("heavyGrainLands", header[-1] == "inFlight" and inFlight[0] == 5 and inFlight[-1] == 4
      and land is not None and all(n == 5 for r, n in zip(rows, inFlight) if r["time"] < land)
      and state[B]["inFlight"] == "0" and state[A]["inFlight"] == "1",
      f"inFlight 5 from the start until {land} s, then 4 (B back in the bed at y = "
      f"{states[ts[-1]][B]['y'] * 1e3:.4g} mm)")
# the coupling's warnings (sedimentFlux.dat's own, a disc out of the domain, are not the flight rule's)
warnings = log.count("FOAM Warning") - log.count("Foam::ddaFoam::sedimentFlux::")
named = log.count("Disc 13 is in flight at (0.00")
dMoved = max(abs(states[t][D][k]) for t in ts for k in ("vx", "vy"))
check("outsideGrainReportedOnce", warnings == 1 and named == 1 and dMoved == 0.0
      and state[D]["inFlight"] == "1",
      f"{warnings} warning(s), {named} naming disc 13 at (0.0045 0.0065); its largest speed {dMoved:g} m/s")

# --- serial against 2 ranks ----------------------------------------------------------
tp = times(parallel)
dMin = min(r["d"] for r in states[ts[0]])
ePos = eVel = 0.0
for t in ts:
    a_, b_ = states[t], discs(parallel, t)
    ePos = max(ePos, max(max(abs(a[k] - b[k]) for k in ("x", "y")) for a, b in zip(a_, b_)) / dMin)
    eVel = max(eVel, max(max(abs(a[k] - b[k]) for k in ("vx", "vy")) for a, b in zip(a_, b_)) / U)
check("serialEqualsTwoRanks", tp == ts and ePos < 1e-10 and eVel < 1e-9
      and os.path.isdir(os.path.join(parallel, "processor1")),
      f"{len(ts)} write times, 2 ranks: positions to {ePos:.1e} d, velocities to {eVel:.1e} U")

# --- restart ---------------------------------------------------------------------------
later = [t for t in ts if float(t) > 0.1 + 1e-9]
same = [t for t in later if all(
    os.path.isfile(os.path.join(restart, t, f))
    and open(os.path.join(serial, t, f)).read() == open(os.path.join(restart, t, f)).read()
    for f in ("discs.csv", "flightState.csv"))]
check("restartIdentical", len(later) > 0 and same == later,
      f"stopped at 0.1 s and continued: discs.csv and flightState.csv identical at {len(same)} of "
      f"{len(later)} later write times")
finish()
