#!/usr/bin/env python3
"""Checks of tests/coupledPolygon: the coupled onset of a square and of a
24-gon against the prescribed-shear polygon threshold of the same grain and
bed (angularShieldsCurve), the 24-gon against the disc, and the polygon's
load and exposure in the coupled run.
    check.py ANGULARSHIELDS.DAT SQUARECASE GON24CASE RESTARTCASE PARALLELCASE ECCASE
RESTARTCASE: the square continued from its 0.1 s to 0.2 s; PARALLELCASE: the
square on 2 ranks to 0.1 s; ECCASE: the square with energyConsistent for 0.01 s.
Onset: the first fluid step at which the polygon's centroid is displaced by
more than 1 % of d (coupling.dat maxDisplacement, the only free body), its
u* the mapped bed shear (uniform in Couette flow), as tests/singleGrain."""
import csv
import math
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.join(here, "..", "..")
sys.path.insert(0, os.path.join(root, "tests", "common"))
sys.path.insert(0, os.path.join(root, "tutorials", "channel", "singleGrain"))
import onset  # noqa: E402
from ddatest import check, coupling_table, finish, read_table  # noqa: E402
from foamio import read_csv  # noqa: E402

refPath, cases = sys.argv[1], {"square": (sys.argv[2], 4), "gon24": (sys.argv[3], 24)}
restart, parallel, implicit = sys.argv[4], sys.argv[5], sys.argv[6]
d, s, g, nu, rhoF = onset.D, onset.S, onset.G, onset.NU, 1000.0
uCr = onset.critical_ustar()
ref = {r["shape"]: r for r in read_table(refPath)}
TOL = 0.02          # the disc's coupled-against-analytic tolerance (tests/singleGrain)


def ustar(theta):
    return math.sqrt(theta * (s - 1) * g * d)


def sphere_laminar(u):
    """Ling's laminar drag and lift on the sphere of diameter d (physics.md, eq. 2)."""
    vf, G = u * u * d / (2 * nu), u * u / nu
    return 3 * math.pi * rhoF * nu * d * vf, rhoF * math.sqrt(nu) * d * d * vf * math.sqrt(G)


for name, (case, sides) in cases.items():
    r = ref.get(name)
    if not check(f"reference[{name}]", r is not None and r["mode"] == "rolling",
                 f"angularShieldsCurve: theta {r['theta']:.6g} [{r['theta_lo']:.6g}, {r['theta_hi']:.6g}], "
                 f"beta {r['beta_deg']:g} deg, {r['mode']}" if r else "no row"):
        continue
    uRef = ustar(r["theta"])
    rows = coupling_table(case)
    start = next((row for row in rows if row["maxDisplacement"] > onset.MOVED * d), None)
    if start is None:
        check(f"onset[{name}]", False, f"no motion up to u* = {rows[-1]['maxUStar'] / uRef:.4f} of the reference")
        continue
    ratio = start["maxUStar"] / uRef
    check(f"onsetAtPrescribedShearThreshold[{name}]", abs(ratio - 1) < TOL,
          f"starts at t = {start['time']:.6g} s, u* = {start['maxUStar']:.6g} m/s = {ratio:.4f} of the "
          f"prescribed-shear threshold {uRef:.6g} m/s (limit {TOL}); {start['maxUStar'] / uCr:.4f} u*_cr of the disc")
    uniform = (start["maxBedShear"] - start["meanBedShear"]) / start["meanBedShear"]
    check(f"uniformBedShear[{name}]", abs(uniform) < 1e-6, f"(max - mean)/mean bed shear {uniform:.1e} at the onset")
    below = [row for row in rows if row["maxUStar"] < 0.98 * uRef and row["time"] > 0.05]
    hold = max(row["maxDisplacement"] for row in below) / d if below else float("nan")
    check(f"holdsBelow[{name}]", bool(below) and hold < onset.MOVED,
          f"largest displacement {hold:.2e} d over {len(below)} steps with u* < 0.98 of the threshold")
    dev = next(row for row in rows if row["time"] > 0.2)
    check(f"rampCrossesThreshold[{name}]", dev["maxUStar"] < 0.98 * uRef and rows[-1]["maxUStar"] > 1.02 * uRef,
          f"u* from {dev['maxUStar'] / uRef:.3f} (t = {dev['time']:g} s) to {rows[-1]['maxUStar'] / uRef:.3f} of it")

    # the load and exposure at the first write time, at rest: body 10 (10 discs, then it)
    forces = read_csv(os.path.join(case, "0.1", "grainForces.csv"))
    grain = next((f for f in forces if int(f["id"]) == 10), None)
    if not check(f"polygonLoaded[{name}]", grain is not None, f"{len(forces)} grains loaded at 0.1 s"):
        continue
    drag, lift = sphere_laminar(grain["uStar"])
    err = max(abs(grain["drag"] / drag - 1), abs(grain["lift"] / lift - 1),
              abs(grain["Fx"] / drag - 1), abs(grain["Fy"] / lift - 1))
    check(f"lingLoadOfDeq[{name}]", err < 1e-9,
          f"drag {grain['drag']:.6e} N, lift {grain['lift']:.6e} N at u* {grain['uStar']:.6g}: Ling's laminar "
          f"sphere of d_eq = d within {err:.1e} (limit 1e-9)")
    total = sum(f["exposedWidth"] for f in forces)
    check(f"widthsAddUpToTheBed[{name}]", abs(total - 2e-3) < 1e-15,
          f"sum of the {len(forces)} exposed widths {total:.17g} m, the row 0.002 m")
    if sides == 4:
        # its s-extent from the pose written at 0.1 s; the drag tilts it by |theta| ~ 2e-4,
        # so the upstream bottom corner, pressed into its disc by an overlap delta, is the
        # leftmost point and the square's outline leaves the disc's arc |theta| delta beyond
        # it: 0 <= extent - width <= |theta| delta, delta < 1e-3 d (the largest overlap of the
        # run is printed in its log, ~2e-4 d)
        with open(os.path.join(case, "0.1", "polygons.csv")) as f:
            p = next(csv.DictReader(f))
        local = [float(v) for v in p["vertices"].split()]
        p = {k: float(p[k]) for k in ("x", "theta")}
        c, sn = math.cos(p["theta"]), math.sin(p["theta"])
        xs = [p["x"] + c * local[2 * k] - sn * local[2 * k + 1] for k in range(len(local) // 2)]
        extent = max(xs) - min(xs)
        short = extent - grain["exposedWidth"]
        check("squareOwnsItsWidth", 0 <= short <= abs(p["theta"]) * 1e-3 * d,
              f"exposed width {grain['exposedWidth']:.12e} m, its extent {extent:.12e} m (tilt"
              f" {p['theta']:.2e} rad): {short:.2e} m short, bound {abs(p['theta']) * 1e-3 * d:.1e}")

# The restart: the polygon's pose, velocity and contact springs and its load at 0.2 s as the
# uninterrupted run's; 2 ranks as the serial run at 0.1 s (the bed-face sums reduced in another
# order). The flow restarts to round-off only (Allrun): bounds 1e-12 d on positions,
# 1e-12 sqrt(g d) on velocities, 1e-12 of the load; a lost spring would be off by its stretch
# (~1e-3 d), a lost load, contact or a polygon missing on a rank by far more.
def rows_of(case, name, time="0.2"):
    with open(os.path.join(case, time, name)) as f:
        return list(csv.DictReader(f))


vScale = math.sqrt(g * d)


def same_polygon(name, other, time, what):
    """The square's pose, velocity and load at time in case other and in the serial run."""
    a, b = rows_of(other, "polygons.csv", time)[0], rows_of(cases["square"][0], "polygons.csv", time)[0]
    dPos = max(abs(float(a[k]) - float(b[k])) for k in ("x", "y")) / d
    dRot = abs(float(a["theta"]) - float(b["theta"]))
    dVel = max(abs(float(a[k]) - float(b[k])) for k in ("vx", "vy")) / vScale
    dSpin = abs(float(a["omega"]) - float(b["omega"])) * d / vScale
    check(name, dPos < 1e-12 and dRot < 1e-12 and dVel < 1e-12 and dSpin < 1e-12,
          f"at {time} s: position {dPos:.1e} d, rotation {dRot:.1e} rad, velocity {dVel:.1e} and spin"
          f" {dSpin:.1e} of sqrt(g d) from {what} (limit 1e-12)")
    la = next(f for f in read_csv(os.path.join(other, time, "grainForces.csv")) if int(f["id"]) == 10)
    lb = next(f for f in read_csv(os.path.join(cases["square"][0], time, "grainForces.csv")) if int(f["id"]) == 10)
    dLoad = max(abs(la[k] / lb[k] - 1) for k in ("Fx", "Fy", "uStar", "exposedWidth"))
    check(name + "Load", dLoad < 1e-12, f"load, u*, exposed width within {dLoad:.1e} of {what} (limit 1e-12)")


same_polygon("restartContinuesThePolygon", restart, "0.2", "the uninterrupted run")
ca, cb = rows_of(restart, "polygonContacts.csv"), rows_of(cases["square"][0], "polygonContacts.csv")
keys = [k for k in ca[0] if k not in ("i", "kind", "k", "feature", "wall", "slipping")] if ca else []
dSpring = max((abs(float(x[k]) - float(y[k])) / max(1e-300, max(abs(float(y[k])) for y in cb))
               for x, y in zip(ca, cb) for k in keys), default=float("nan"))
check("restartKeepsTheContacts", len(ca) == len(cb) > 0
      and all(x[k] == y[k] for x, y in zip(ca, cb) for k in ("i", "k", "slipping")) and dSpring < 1e-9,
      f"{len(ca)} polygon contacts at 0.2 s ({len(cb)} uninterrupted), their columns within {dSpring:.1e}"
      f" of the largest of each (limit 1e-9)")
same_polygon("twoRanksAsSerial", parallel, "0.1", "the serial run")

# energyConsistent: n = ceil(deltaT stepsPerContact/t_c), t_c = pi sqrt(m_eff/kn), m_eff = m/2
# with m the polygon's (the sphere rule of d_eq: rho_s pi d^3/6), the only free body (a rule on
# the discs alone would give no contact time, 1 sub-step); kn 1, stepsPerContact 20 (default)
m = 2650.0 * math.pi * d ** 3 / 6
nExpected = math.ceil(2.5e-4 * 20 / (math.pi * math.sqrt(0.5 * m / 1.0)))
rows = coupling_table(implicit)
subs = sorted({int(row["substeps"]) for row in rows})
moved = max(row["maxDisplacement"] for row in rows) / d
check("energyConsistentSubstepsOfThePolygon", subs == [nExpected] and moved < onset.MOVED,
      f"{len(rows)} fluid steps of {subs} sub-steps, expected {nExpected} (t_c of m = {m:.4e} kg);"
      f" the square moved {moved:.1e} d (at rest, limit {onset.MOVED})")

# The 24-gon's faces at -+30 deg from the vertical touch the grains where a disc would: the
# pivot-to-centroid line is the disc's 60 deg but for the contact's offset from the face's
# middle, (r - r_in)/sqrt(3), r_in = (d/2) sqrt(pi/(N tan(pi/N))) ~ (d/2)(1 - pi^2/(6 N^2)).
# The statics F_l + F_d tan(beta) = W then moves theta by at most d(tan beta)/tan beta
# = d beta/(sin beta cos beta) = 4 (r - r_in)/(3 r_in) ~ 2 pi^2/(9 N^2) (0.38 % at N = 24,
# drag-dominated; lift only lowers the sensitivity). Plus the bracket (0.2 %) and the penalty
# overlap's pivot shift (1e-3 allowed; 4e-4 measured for the square, PolygonGrainTest).
# (An N-gon with no face at 30 deg rests on a vertex up to pi/N off the disc's line instead:
# O(1/N), e.g. 7 % below the disc at N = 32.)
N = 24
rIn = 0.5 * d * math.sqrt(math.pi / (N * math.tan(math.pi / N)))
bound = 4 * (0.5 * d - rIn) / (3 * rIn)
r24 = ref.get("gon24")
if r24:
    dev = r24["ratio_disc"] - 1
    check("gon24PrescribedNearTheDisc", abs(dev) < bound + 0.002 + 1e-3,
          f"theta_24 / theta_disc - 1 = {dev:.2e}, bound 2 pi^2/(9 N^2) = {bound:.2e} + bracket 2e-3 + penalty 1e-3")
    rows = coupling_table(cases["gon24"][0])
    start = next((row for row in rows if row["maxDisplacement"] > onset.MOVED * d), None)
    if start:
        ratio = start["maxUStar"] / uCr
        check("gon24CoupledNearTheDisc", abs(ratio - 1) < TOL + 0.5 * bound,
              f"coupled onset {ratio:.4f} u*_cr of the disc (u* ~ theta^(1/2): limit {TOL} + {0.5 * bound:.1e})")
finish()
