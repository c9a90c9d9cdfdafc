#!/usr/bin/env python3
"""The flat bed of tests/sharedDiscs run serially, on 2 ranks replicated and
on 2 ranks shared (discDecomposition.H): the ranks' shares of the discs, the
shared run against the replicated one (the same flow decomposition: equal
to the bit) and against the serial one (round-off of the flow's sums)."""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import read_csv  # noqa: E402
from ddatest import check, coupling_table, finish, read_table, written_times  # noqa: E402

serial, replicated, shared = sys.argv[1:4]
d = 2e-4
log = open(os.path.join(shared, "log.ddaPisoFoam")).read()

# the shares: "[r] discDecomposition: rank r holds H of N discs: O owned + X halo"
shares = [tuple(int(g) for g in m.groups()) for m in
          re.finditer(r"rank (\d+) holds (\d+) of (\d+) discs: (\d+) owned \+ (\d+) halo", log)]
n = shares[0][2] if shares else 0
ok = len(shares) == 2 and {s[0] for s in shares} == {0, 1} and sum(s[3] for s in shares) == n and all(
    abs(s[3] - n / 2) <= 0.1 * n / 2 and s[1] <= 1.1 * n / 2 for s in shares)
check("halfTheDiscsPerRank", ok, ", ".join(f"rank {s[0]}: {s[1]} of {s[2]} held ({s[3]} owned + {s[4]} halo)"
                                           for s in sorted(shares)))
# the rank's World is kept between fluid steps: its share every fluid step
# "[r] discDecomposition: rank r at time t: H discs held, O owned"
steps = [(int(m.group(1)), int(m.group(2)), int(m.group(3))) for m in
         re.finditer(r"rank (\d+) at time \S+: (\d+) discs held, (\d+) owned", log)]
nFluid = len(coupling_table(shared))
bad = [s for s in steps if abs(s[2] - n / 2) > 0.1 * n / 2 or s[1] > 1.1 * n / 2]
check("halfTheDiscsEveryFluidStep", n > 0 and len(steps) == 2 * nFluid and not bad,
      f"{len(steps)} per-rank counts over {nFluid} fluid steps, owned {min(s[2] for s in steps)}-"
      f"{max(s[2] for s in steps)}, held at most {max(s[1] for s in steps)} of {n}"
      + (f"; outside 10 % of half: {bad[:3]}" if bad else "") if steps else "no per-step counts logged")
# "[r] discDecomposition: rank r: at most ... ; S splits (E with new strip edges), H discs
# handed over to this rank"
ends = [(int(m.group(1)), int(m.group(2)), int(m.group(3))) for m in
        re.finditer(r"rank (\d+): at most .*?; (\d+) splits \(\d+ with new strip edges\), (\d+) discs"
                    r" handed over", log)]
check("handOvers", len(ends) == 2 and all(e[1] == ends[0][1] for e in ends) and 0 < ends[0][1] < nFluid
      and sum(e[2] for e in ends) > 0,
      ", ".join(f"rank {e[0]}: {e[1]} splits, {e[2]} discs handed over to it" for e in sorted(ends))
      + f" ({nFluid} fluid steps)")
# the envelope per strip, from the rank's discs (owned + halo) at every fluid step, the first
# included (the first split is made before it): "E envelopes of its strip, the last from H discs held (of N)"
envs = [(int(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))) for m in
        re.finditer(r"rank (\d+): at most .*? (\d+) envelopes of its strip, the last from (\d+) discs"
                    r" held \(of (\d+)\)", log)]
check("envelopePerRank", len(envs) == 2 and all(e[1] == nFluid and e[2] <= 1.1 * e[3] / 2 for e in envs),
      ", ".join(f"rank {e[0]}: {e[1]} envelopes of its strip in {nFluid} fluid steps, the last from {e[2]} of"
                f" {e[3]} discs" for e in sorted(envs)))
# the flight rule per strip, on the rank's discs, at every fluid step: "R flight rules of its
# discs, at most S discs' states sent" (the grains in flight and lifting off)
rules = [(int(m.group(1)), int(m.group(2)), int(m.group(3))) for m in
         re.finditer(r"rank (\d+): at most .*? (\d+) flight rules of its discs, at most (\d+) discs'"
                     r" states sent", log)]
check("flightRulePerRank", len(rules) == 2 and all(r[1] == nFluid and r[2] < n / 2 for r in rules),
      ", ".join(f"rank {r[0]}: {r[1]} flight rules of its discs in {nFluid} fluid steps, at most {r[2]}"
                f" states sent" for r in sorted(rules)))
edges = [float(x) for x in re.search(r"strips along x, edges \(([^)]*)\)", log).group(1).split()]


def owner(x):
    return sum(1 for e in edges if x >= e)


times = written_times(shared)
check("writeTimes", times == written_times(replicated) == written_times(serial) == ["0.025", "0.05"],
      f"discs written at {times}")
cols = ("x", "y", "theta", "vx", "vy", "omega")
for t in times:
    r, s = read_csv(os.path.join(replicated, t, "discs.csv")), read_csv(os.path.join(shared, t, "discs.csv"))
    e = max(abs(a[k] - b[k]) for a, b in zip(r, s) for k in cols) if len(r) == len(s) == n else 1.0
    check(f"sharedEqualsReplicated_t{t}", e == 0.0, f"{len(s)} discs, largest difference of {cols} {e:.1e}")
    same = [f for f in ("contacts.csv", "grainForces.csv", "flightForces.csv", "flightState.csv")
            if open(os.path.join(replicated, t, f)).read() == open(os.path.join(shared, t, f)).read()]
    check(f"sameFiles_t{t}", len(same) == 4, f"identical: {', '.join(same)}")
cr, cs = coupling_table(replicated), coupling_table(shared)
keys = ("time", "substeps", "exposedGrains", "loadedGrains", "meanBedShear", "maxBedShear", "maxUStar",
        "maxDisplacement", "inFlight")
check("sameCouplingEveryStep", len(cr) == len(cs) > 0 and all(a[k] == b[k] for a, b in zip(cr, cs) for k in keys),
      f"{len(cs)} fluid steps, columns {', '.join(keys)} equal")
fr = open(os.path.join(replicated, "postProcessing", "ddaCoupling", "0", "sedimentFlux.dat")).read()
fs = open(os.path.join(shared, "postProcessing", "ddaCoupling", "0", "sedimentFlux.dat")).read()
check("sameSedimentFlux", fr == fs, "sedimentFlux.dat identical")

# serial against shared: round-off of the flow's sums, amplified as the grains tumble
for t, bound in (("0.025", 1e-9), ("0.05", None)):
    a, b = read_csv(os.path.join(serial, t, "discs.csv")), read_csv(os.path.join(shared, t, "discs.csv"))
    c = read_csv(os.path.join(replicated, t, "discs.csv"))
    e = max(abs(p[k] - q[k]) for p, q in zip(a, b) for k in ("x", "y")) / d
    eRep = max(abs(p[k] - q[k]) for p, q in zip(a, c) for k in ("x", "y")) / d
    if bound:
        check(f"sameAsSerial_t{t}", e < bound, f"max |x difference| {e:.1e} d (bound {bound:g} d)")
    else:
        # the bound: the replicated run's own distance to the serial one
        check(f"sameAsSerial_t{t}", e <= eRep,
              f"max |x difference| {e:.1e} d, the replicated run's {eRep:.1e} d")
start, end = read_csv(os.path.join(shared, "constant", "discs.csv")), read_csv(os.path.join(shared, "0.05", "discs.csv"))
crossed = sum(1 for a, b in zip(start, end) if owner(a["x"]) != owner(b["x"]))
check("handedOver", crossed > 0, f"{crossed} discs end in another strip than they started in")

# the state terms of the merged scene (World::updateEnergy) against the replicated run's
# integrator sums: the same discs, summed in another order (the file's 12 digits)
es, er, eh = (read_table(os.path.join(c, "postProcessing", "dda", "0", "energy.dat"))
              for c in (serial, replicated, shared))
kin = max(abs(a[k] - b[k]) / max(abs(x[k]) for x in er) for a, b in zip(er, eh)
          for k in ("kinetic", "gravitational", "elasticNormal", "elasticTangential"))
check("stateEnergyAsReplicated", len(er) == len(eh) == len(es) and kin < 1e-10,
      f"{len(eh)} energy rows, largest difference of the kinetic, gravitational and elastic terms"
      f" {kin:.1e} of their largest")
# the dissipation: each pair counted once, by the owner of its first disc (the halo pairs'
# recomputed from their contacts and the displacements: round-off of v = dx/dt)
dis = max(abs(a[k] - b[k]) / max(abs(x[k]) for x in er) for a, b in zip(er, eh)
          for k in ("dissipatedFriction", "dissipatedDamping", "externalWork"))
check("dissipationAsReplicated", len(er) == len(eh) and dis < 1e-9,
      f"largest difference of the dissipated friction and damping energy and the external work"
      f" {dis:.1e} of their largest (friction {eh[-1]['dissipatedFriction']:.4g} J, damping"
      f" {eh[-1]['dissipatedDamping']:.4g} J at the end)")
finish()
