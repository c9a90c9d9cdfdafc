#!/usr/bin/env python3
"""Checks of tests/cyclicSeam: the loose grain crossing the cyclic seam
(run "seam") moves exactly as the same grain 1 mm upstream, inside the
period (run "middle"): the channel is invariant under the shift, so any
difference is the seam's doing. Compared at every write time (every
0.5 ms): position (through the period), velocity and spin, its contacts
(partners shifted by 5 fixed grains) with their gaps and tangential history;
at each crossing of the seam between two writes, the speed before and after
and the contacts on both sides; the grains' exposed widths and loads
(grainForces.csv, fixed grains shifted alike). The runs differ by round-off only
(positions 1 mm apart, bed faces 20 faces apart): 1e-9 of d for lengths,
1e-9 of the largest speed for velocities (1e-6 of the speed itself at a
crossing), 1e-6 of the largest |g_T| for the tangential history. The 2-rank
run of "seam" equals the serial one to the same tolerances.
An explicit 'periodic' entry of another length than the mesh's stops
ddaPisoFoam before any output, naming the entry; one equal to it runs.
    check.py SEAM MIDDLE PARALLEL CONFLICT MATCH"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import read_csv  # noqa: E402
from ddatest import check, finish, written_times  # noqa: E402

seam, middle, parallel, conflict, match = sys.argv[1:6]
d, L, shift, nFixed = 2e-4, 2e-3, 1e-3, 10
grain = nFixed   # the loose grain's index (the last row of discs.csv)


def wrap(x):
    """x - L round(x/L): the nearest image of a distance along the period."""
    return x - L * round(x / L)


def grainContacts(case, name, partnerShift):
    """The loose grain's contacts: {fixed partner (shifted): (gN, gT)}."""
    out = {}
    for c in read_csv(os.path.join(case, name, "contacts.csv")):
        i, k = int(c["i"]), int(c["k"])
        if int(c["wall"]) or grain not in (i, k):
            continue
        other = i if k == grain else k
        out[(other + partnerShift) % nFixed] = (c["gN"], c["gT"])
    return out


ts, tm = written_times(seam), written_times(middle)
check("sameWriteTimes", ts == tm and len(ts) >= 19, f"{len(ts)} and {len(tm)} write times")
gs = {t: read_csv(os.path.join(seam, t, "discs.csv"))[grain] for t in ts}
gm = {t: read_csv(os.path.join(middle, t, "discs.csv"))[grain] for t in tm}
vScale = max(max(abs(g["vx"]), abs(g["vy"])) for g in gm.values())

# the roll: the middle run's grain moves by a few grains, and the seam run's crosses
travel = max(wrap(g["x"] - 0.0009999998) for g in gm.values())
crossings = [(a, b) for a, b in zip(ts, ts[1:]) if abs(gs[a]["x"] - gs[b]["x"]) > 0.5 * L]
check("grainCrossesTheSeam", travel > 2 * d and crossings,
      f"the grain rolls {travel / d:.2f} d, top speed {vScale:.3g} m/s; crosses the seam between "
      f"{len(crossings)} pairs of consecutive writes")

# the same motion, seam or not
ex = max(abs(wrap(gs[t]["x"] - gm[t]["x"] - shift)) for t in ts) / d
ey = max(abs(gs[t]["y"] - gm[t]["y"]) for t in ts) / d
ev = max(max(abs(gs[t]["vx"] - gm[t]["vx"]), abs(gs[t]["vy"] - gm[t]["vy"]),
             abs(gs[t]["omega"] - gm[t]["omega"]) * 0.5 * d) for t in ts) / vScale
check("sameMotionAsInTheMiddle", ex < 1e-9 and ey < 1e-9 and ev < 1e-9,
      f"max |x difference| (through the period) {ex:.1e} d, |y difference| {ey:.1e} d, "
      f"velocity difference {ev:.1e} of {vScale:.3g} m/s over {len(ts)} write times")
inside = all(0 <= g["x"] < L for g in gs.values())
check("grainStaysInThePeriod", inside, "x in [0, L) at every write time")

for n, (a, b) in enumerate(crossings):
    for label, t in (("before", a), ("after", b)):
        sS = (gs[t]["vx"] ** 2 + gs[t]["vy"] ** 2) ** 0.5
        sM = (gm[t]["vx"] ** 2 + gm[t]["vy"] ** 2) ** 0.5
        ok = sS > 0 and abs(sS - sM) < 1e-6 * sM + 1e-12 * vScale
        if n == 0 or not ok:
            check(f"speed_{label}Crossing{n}", ok,
                  f"t = {t}: speed {sS:.9g} m/s at x = {gs[t]['x'] * 1e3:.10f} mm, in the middle run "
                  f"{sM:.9g} m/s (relative difference {abs(sS - sM) / sM:.1e})")

# the contacts: same partners (shifted by 5 grains), same gaps and tangential history
gTScale = max([abs(c[1]) for t in tm for c in grainContacts(middle, t, 0).values()] + [1e-300])
bad, counts = [], []
for t in ts:
    cs, cm = grainContacts(seam, t, 0), grainContacts(middle, t, 5)
    counts.append(len(cs))
    if set(cs) != set(cm):
        bad.append(f"t = {t}: partners {sorted(cs)} and {sorted(cm)}")
        continue
    for k in cs:
        if abs(cs[k][0] - cm[k][0]) > 1e-9 * d or abs(cs[k][1] - cm[k][1]) > 1e-6 * gTScale:
            bad.append(f"t = {t}, partner {k}: (gN, gT) {cs[k]} and {cm[k]}")
check("sameContactsAsInTheMiddle", not bad and max(counts) >= 1,
      bad[0] if bad else f"the same partners, gaps and g_T at every write time; contact counts "
      f"{min(counts)}-{max(counts)} (max |g_T| {gTScale:.2e} m)")
# across the seam: both neighbours, the last fixed grain (9) and the first (0), on both sides
across = [(a, b) for a, b in crossings
          if set(grainContacts(seam, a, 0)) == set(grainContacts(seam, b, 0)) == {0, 9}]
if across:
    a, b = across[0]
    ca, cb = grainContacts(seam, a, 0), grainContacts(seam, b, 0)
    detail = (f"{len(across)} of {len(crossings)} crossings with the contacts on grains 9 and 0 on both "
              f"sides; first: g_T(0) {ca[0][1]:.4e} -> {cb[0][1]:.4e} m, g_T(9) {ca[9][1]:.4e} -> "
              f"{cb[9][1]:.4e} m (t = {a} -> {b})")
else:
    detail = "no crossing with the grain touching both grains across the seam"
check("contactsKeptAcrossTheSeam", len(across) >= 1, detail)

# the exposure and the loads (grainForces.csv): the same grains loaded (fixed ones shifted by 5), the
# same exposed widths; in the uniform Couette shear the loads follow the exposure being found at all
def exposures(case, name, partnerShift):
    out = {}
    for g in read_csv(os.path.join(case, name, "grainForces.csv")):
        i = int(g["id"])
        out[i if i == grain else (i + partnerShift) % nFixed] = (g["exposedWidth"], g["Fx"], g["Fy"])
    return out


bad, seamWidths = [], []
fScale = max(abs(e[grain][1]) for e in (exposures(middle, t, 5) for t in tm) if grain in e)
for t in ts:
    es, em = exposures(seam, t, 0), exposures(middle, t, 5)
    if set(es) != set(em):
        bad.append(f"t = {t}: loaded grains {sorted(es)} and {sorted(em)}")
        continue
    for k in es:
        if abs(es[k][0] - em[k][0]) > 1e-9 * d or max(abs(es[k][1] - em[k][1]), abs(es[k][2] - em[k][2])) > 1e-9 * fScale:
            bad.append(f"t = {t}, grain {k}: (width, Fx, Fy) {es[k]} and {em[k]}")
    if grain in es and (gs[t]["x"] < 0.5 * d or gs[t]["x"] > L - 0.5 * d):
        seamWidths.append(es[grain][0])
check("sameExposureAndLoadsAsInTheMiddle", not bad and seamWidths,
      bad[0] if bad else f"the same loaded grains, exposed widths and loads at every write time; the loose "
      f"grain within d/2 of the seam at {len(seamWidths)} of them, exposed over "
      f"{min(seamWidths) / d:.4f}-{max(seamWidths) / d:.4f} d there")

# serial = 2 ranks
tp = written_times(parallel)
gp = {t: read_csv(os.path.join(parallel, t, "discs.csv"))[grain] for t in tp}
if tp == ts:
    e = max(max(abs(gs[t]["x"] - gp[t]["x"]), abs(gs[t]["y"] - gp[t]["y"])) for t in ts) / d
    ev = max(max(abs(gs[t]["vx"] - gp[t]["vx"]), abs(gs[t]["vy"] - gp[t]["vy"])) for t in ts) / vScale
    check("serialEqualsTwoRanks", e < 1e-9 and ev < 1e-9 and os.path.isdir(os.path.join(parallel, "processor1")),
          f"max |position difference| {e:.1e} d, velocity {ev:.1e} of the top speed, 2 ranks")
else:
    check("serialEqualsTwoRanks", False, f"write times {len(tp)} and {len(ts)}")
log = open(os.path.join(parallel, "log.ddaPisoFoam")).read()
check("periodFromTheMesh", "cyclic channel" in log and "periodic along x" in log,
      "the 2-rank run logs the period it took from the cyclic ends")
code = int(open(os.path.join(conflict, "exitCode")).read())
log = open(os.path.join(conflict, "log.ddaPisoFoam")).read()
written = [n for n in os.listdir(conflict) if n not in ("0", "0.orig") and n[0].isdigit()]
check("conflictingEntryStops", code != 0 and "Entry 'periodic'" in log and "conflicts with the period (origin 0, length 0.002) of the mesh" in log
      and re.search(r"length 0\.00(21|20999)", log) and not written and not os.path.isdir(os.path.join(conflict, "postProcessing")),
      f"exit code {code}, FatalIOError names the entry and both periods, no time folder or postProcessing written")
code = int(open(os.path.join(match, "exitCode")).read())
log = open(os.path.join(match, "log.ddaPisoFoam")).read()
check("matchingEntryRuns", code == 0 and "periodic along x" in log, f"exit code {code}")
finish()
