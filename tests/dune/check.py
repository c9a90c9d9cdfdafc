#!/usr/bin/env python3
"""Checks of tests/dune: the short dune case in serial and on 2 ranks.
    check.py SERIAL PARALLEL SPINUP_END EARLY END KICK

Serial against 2 ranks (coupled run SPINUP_END -> END from the same fields):
every solver is converged to 1e-13, so the runs differ by the order of the
floating-point sums only: the first step agrees to 1e-13 (measured 3e-15;
with the cyclic pair split between the ranks it was 4e-8, see the case's
decomposeParDict), then the
difference grows about 1.3x a step as the crest grains start to tumble.
At EARLY (the first write, 10 steps): every step's largest displacement
and u* to 1e-9 (of d, of the largest u*), the discs to 1e-9 d, the mesh
points to 1e-8 of the largest bed motion, the grain loads and the bed
shear of every face to 1e-6 of the largest (measured 5e-11, 2e-9, 4e-9,
9e-9). To END (40 steps): every step within 1e-5, the discs within 1e-4 d.

Physics of the bed shear (serial, at SPINUP_END and EARLY, before the crest
is reshaped; the lee also at END), from the signed
u* = sign(-tau_x) sqrt(|tau|) of the bed faces:
  - upstream flat bed: mean over [toe - 3h, toe - h] (h the heap height);
  - its maximum over the heap lies on the stoss side, in the upper third
    of the stoss face or within 2 d past the crest, and is above 1.2 x the
    upstream value (the flow accelerates over the heap);
  - the lee face (from 2 d past the crest to the lee toe) is sheltered:
    its mean u* below 0.5 x upstream, and reversed (u* < 0) somewhere.
Grains and bed (serial, END): some grains moved (> 0.1 d), none of the lee
face (all start at most 4 d past the middle of the top row) nor of the lower third of the
heap, the one that moved most from the top row (the crest's); the mesh
points within 6 d of the crest moved by
> 0.05 d near the crest and by < 1e-3 d on the flat bed, and the smallest
cell volume ratio of the motion stayed above 0.5.
The bed follows the grains at rest only (every write time from EARLY to
END): the highest bed face centre is never above the top of the highest
grain of the bed by more than half a grain (serial), where a grain is of
the bed when its clearance (how far it would fall along y before touching
another grain, computed here from discs.csv) is at most 0.5 d; the grains
in flight of the solver's flightState.csv (serial and 2 ranks) are all
clear of the bed by more than 0.5 d. The same in KICK, the serial run
continued from END for 20 steps with the highest free grain kicked upward
at 0.4 m/s (a grain lifted off the crest, kick.py): it is in flight (clear
of the bed by > 0.5 d at the write times, in a fluid cell, its drag along
the flow), and the bed does not follow it.
"""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import patch_values, read_csv  # noqa: E402
from ddatest import check, coupling_table, finish  # noqa: E402

serial, parallel, spin, early, end, kick = sys.argv[1:7]


def points(path):
    text = open(path).read()
    m = re.search(r"\n(\d+)\s*\n\(", text)
    n = int(m.group(1))
    return [tuple(float(v) for v in t.split()) for t in re.findall(r"\(([^()]*)\)", text[m.end():])[:n]]


ref = read_csv(os.path.join(serial, "constant", "discs.csv"))
d = max(r["d"] for r in ref)

# --- serial against 2 ranks ---------------------------------------------------
s, p = coupling_table(serial, spin), coupling_table(parallel, spin)
check("duneSameSteps", len(s) == len(p) > 0 and all(a["substeps"] == b["substeps"] and a["exposedGrains"] == b["exposedGrains"] for a, b in zip(s, p)),
      f"{len(s)} and {len(p)} coupled fluid steps, same sub-step and exposed-grain counts")
first = max(abs(s[0][k] - p[0][k]) / abs(s[0][k]) for k in ("meanBedShear", "maxBedShear", "maxUStar"))
check("duneSameFirstStep", first < 1e-13, f"first coupled step: mean and max bed shear, max u* to {first:.1e}")


def differences(upTo):
    pairs = [(a, b) for a, b in zip(s, p) if a["time"] <= float(upTo) + 1e-9]
    return (max(abs(a["maxDisplacement"] - b["maxDisplacement"]) for a, b in pairs) / d,
            max(abs(a["maxUStar"] - b["maxUStar"]) for a, b in pairs) / max(a["maxUStar"] for a in s), len(pairs))


eDisp, eU, n = differences(early)
check("duneSameTrajectoryEarly", eDisp < 1e-9 and eU < 1e-9,
      f"every step of the first {n}: max difference of the largest grain displacement {eDisp:.1e} d, "
      f"of the largest u* {eU:.1e}")
eDisp, eU, n = differences(end)
check("duneTrajectoryBounded", eDisp < 1e-5 and eU < 1e-5,
      f"largest grain displacement {s[-1]['maxDisplacement'] / d:.3g} d at {end} s; max difference over all {n} steps "
      f"{eDisp:.1e} d, of the largest u* {eU:.1e}")


def discDifference(t):
    a_, b_ = (read_csv(os.path.join(c, t, "discs.csv")) for c in (serial, parallel))
    return len(a_), len(b_), max(max(abs(a[k] - b[k]) for k in ("x", "y")) for a, b in zip(a_, b_)) / d


na, nb, e = discDifference(early)
check("duneSameDiscs", na == nb == len(ref) and e < 1e-9, f"{na} discs at {early} s, max |position difference| {e:.1e} d")
na, nb, e = discDifference(end)
check("duneDiscsBounded", na == nb == len(ref) and e < 1e-4, f"{na} discs at {end} s, max |position difference| {e:.1e} d")
gs = read_csv(os.path.join(serial, early, "grainForces.csv"))
gp = read_csv(os.path.join(parallel, early, "grainForces.csv"))
fScale = max(max(abs(a["Fx"]), abs(a["Fy"])) for a in gs)
eF = max(max(abs(a[k] - b[k]) for k in ("Fx", "Fy")) for a, b in zip(gs, gp)) / fScale
check("duneSameGrainLoads", len(gs) == len(gp) > 0 and eF < 1e-6,
      f"{len(gs)} loaded grains at {early} s, max load difference {eF:.1e} of the largest")
p0 = points(os.path.join(serial, "constant", "polyMesh", "points"))
ps = points(os.path.join(serial, early, "polyMesh", "points"))
pp = points(os.path.join(parallel, early, "polyMesh", "points"))
moved = max(math.hypot(a[0] - b[0], a[1] - b[1]) for a, b in zip(ps, p0))
eP = max(math.hypot(a[0] - b[0], a[1] - b[1]) for a, b in zip(ps, pp)) / max(moved, 1e-300)
check("duneSameMesh", len(ps) == len(pp) == len(p0) and moved > 0 and eP < 1e-8,
      f"{len(ps)} points at {early} s, largest motion {moved / d:.3g} d, max serial-parallel difference "
      f"{eP:.1e} of it")
nBed = len(patch_values(os.path.join(serial, early, "C"), "bed"))
ts = patch_values(os.path.join(serial, early, "wallShearStress"), "bed", nBed)
tp = patch_values(os.path.join(parallel, early, "wallShearStress"), "bed", nBed)
tScale = max(abs(a[0]) for a in ts)
eT = max(abs(a[0] - b[0]) for a, b in zip(ts, tp)) / tScale
check("duneSameBedShear", len(tp) == nBed and eT < 1e-6,
      f"{nBed} bed faces at {early} s, max difference {eT:.1e} of the largest")
check("duneRanMpi", os.path.isdir(os.path.join(parallel, "processor1")) and
      not os.path.exists(os.path.join(parallel, "processor0", end, "discs.csv")),
      "2 ranks; discs written once, into the case folder")

# --- the bed shear over the heap ----------------------------------------------
for t in (spin, early, end):
    C = patch_values(os.path.join(serial, t, "C"), "bed")
    tau = patch_values(os.path.join(serial, t, "wallShearStress"), "bed", len(C))
    faces = sorted((c[0], c[1], math.copysign(math.sqrt(math.hypot(a[0], a[1])), -a[0])) for c, a in zip(C, tau))
    yFlat = min(y for _, y, _ in faces)
    heap = [f for f in faces if f[1] > yFlat + 1e-3 * d]
    xToeUp, xToeDown = heap[0][0], heap[-1][0]
    xCrest, yCrest = max(heap, key=lambda f: f[1])[:2]
    h = yCrest - yFlat
    up = [u for x, _, u in faces if xToeUp - 3 * h <= x <= xToeUp - h]
    uUp = sum(up) / len(up)
    uMax, xMax = max((u, x) for x, _, u in heap)
    lee = [u for x, _, u in heap if x > xCrest + 2 * d]
    uLee = sum(lee) / len(lee)
    stossTop = xCrest - (xCrest - xToeUp) / 3
    if t != end:
        check(f"duneShearStossMax_t{t}", stossTop <= xMax <= xCrest + 2 * d and uMax > 1.2 * uUp,
              f"max u* {uMax:.4g} m/s at x = {xMax * 1e3:.2f} mm (crest {xCrest * 1e3:.2f} mm, upper third of the "
              f"stoss face from {stossTop * 1e3:.2f} mm) = {uMax / uUp:.3g} x the upstream flat bed's {uUp:.4g} m/s")
    check(f"duneShearLee_t{t}", uLee < 0.5 * uUp and min(lee) < 0,
          f"lee face: mean u* {uLee:.3g} m/s = {uLee / uUp:.2f} x upstream, smallest {min(lee):.3g} m/s (reversed)")

# --- the grains that moved and the bed ----------------------------------------
ds_ = read_csv(os.path.join(serial, end, "discs.csv"))
ps = points(os.path.join(serial, end, "polyMesh", "points"))
yTop = max(r["y"] for r in ref)
yBase = min(r["y"] for r in ref)
movedGrains = [(math.hypot(b["x"] - a["x"], b["y"] - a["y"]) / d, a) for a, b in zip(ref, ds_)]
movedGrains = sorted(((m, a) for m, a in movedGrains if m > 0.1), key=lambda g: -g[0])
topRow = [r["x"] for r in ref if r["y"] > yTop - 0.1 * d]
xC = 0.5 * (min(topRow) + max(topRow))     # the crest: the middle of the top row
where = all(a["x"] <= xC + 4 * d and a["y"] - yBase >= (yTop - yBase) / 3 for _, a in movedGrains)
check("duneCrestGrainsMove", len(movedGrains) > 0 and where and movedGrains[0][1]["y"] > yTop - 0.1 * d,
      f"{len(movedGrains)} grains moved > 0.1 d by {end} s, none from the lee face or the lower third: {where}; "
      f"the one that moved most ({movedGrains[0][0] if movedGrains else 0:.3g} d) from the top row: "
      f"{bool(movedGrains) and movedGrains[0][1]['y'] > yTop - 0.1 * d}")
halfBase = 0.5 * (xToeDown - xToeUp)
yFlat0 = min(b[1] for b in p0)
flat = [math.hypot(a[0] - b[0], a[1] - b[1]) / d for a, b in zip(ps, p0)
        if abs(b[1] - yFlat0) < 1e-6 * d and abs(b[0] - xC) > halfBase + 2 * d]
crestMoved = max(math.hypot(a[0] - b[0], a[1] - b[1]) / d for a, b in zip(ps, p0) if abs(b[0] - xC) <= 6 * d)
ratios = [float(v) for v in re.findall(r"smallest volume ratio ([0-9.eE+-]+)", open(os.path.join(serial, "log.ddaPisoFoam")).read())]
check("duneBedFollows", crestMoved > 0.05 and len(flat) > 0 and max(flat) < 1e-3 and min(ratios) > 0.5,
      f"mesh points within 6 d of the crest moved up to {crestMoved:.3g} d, the {len(flat)} flat-bed points "
      f"{max(flat or [0]):.1e} d; smallest cell volume ratio of the motion {min(ratios):.3g}")


# --- the bed follows the grains at rest --------------------------------------
def clearances(grains):
    """Fall distance along y of every free grain onto the others (inf: none below)."""
    out = []
    for i, a in enumerate(grains):
        best = math.inf
        for j, b in enumerate(grains):
            reach = 0.5 * (a["d"] + b["d"])
            dx = a["x"] - b["x"]
            if j != i and abs(dx) < reach:
                best = min(best, a["y"] - b["y"] - math.sqrt(reach * reach - dx * dx))
        out.append(best)
    return out


def bedBelowGrainsAtRest(cases, after):
    """Largest (highest bed face - top of the highest grain of the bed)/d over the write times of
    cases[0] after the time 'after'; the grain-times in flight of all cases and whether all were
    clear of the bed by > 0.5 d; the rows of flightForces.csv of cases[0]."""
    worst, ok, nFlight, forces = -math.inf, True, 0, []
    writes = sorted((t for t in os.listdir(cases[0]) if re.fullmatch(r"[0-9.]+", t)
                     and float(t) > float(after) + 1e-9
                     and os.path.isfile(os.path.join(cases[0], t, "discs.csv"))), key=float)
    for case in cases:
        for t in writes:
            grains = read_csv(os.path.join(case, t, "discs.csv"))
            c = clearances(grains)
            if case == cases[0]:
                topRest = max(g["y"] + 0.5 * g["d"] for g, ci in zip(grains, c) if ci <= 0.5 * g["d"])
                yFace = max(y for _, y, _ in patch_values(os.path.join(case, t, "C"), "bed"))
                worst = max(worst, (yFace - topRest) / d)
                path = os.path.join(case, t, "flightForces.csv")
                forces += read_csv(path) if os.path.isfile(path) else []
            path = os.path.join(case, t, "flightState.csv")
            if not os.path.isfile(path):
                ok = False
                continue
            for g, ci, st in zip(grains, c, read_csv(path)):
                if int(st["inFlight"]) == 1:
                    nFlight += 1
                    ok = ok and ci > 0.5 * g["d"]
    return worst, ok, nFlight, forces, len(writes)


worst, flightOk, nFlight, _, nWrites = bedBelowGrainsAtRest((serial, parallel), spin)
check("duneBedBelowGrainsAtRest", worst <= 0.5 and flightOk,
      f"at {nWrites} write times, serial and 2 ranks: the highest bed face is at most {worst:.3g} d above the "
      f"top of the highest grain of the bed (bound 0.5 d); {nFlight} grain-times in flight, all clear of the bed "
      f"by > 0.5 d: {flightOk}")
worst, flightOk, nFlight, forces, nWrites = bedBelowGrainsAtRest((kick,), end)
dragOk = len(forces) > 0 and all(int(f["found"]) == 1 and float(f["Fx"]) > 0 for f in forces)
check("duneKickedGrainInFlight", worst <= 0.5 and flightOk and nFlight >= nWrites > 0 and dragOk,
      f"kicked grain: in flight at {nFlight} of {nWrites} write times, clear of the bed by > 0.5 d: {flightOk}, "
      f"in a fluid cell with its drag along the flow: {dragOk} "
      f"(height {max((float(f['clearance']) for f in forces), default=0) / d:.3g} d above the bed); the highest "
      f"bed face at most {worst:.3g} d above the highest grain of the bed (bound 0.5 d)")
finish()
