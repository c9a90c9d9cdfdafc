#!/usr/bin/env python3
"""Serial against 2-rank run of the same coupled case: the loose grain's
trajectory (discs.csv at every write time, coupling.dat every step), its
loads (grainForces.csv) and the bed shear (reconstructed) agree to
round-off. The two runs differ only in the order of floating-point sums
(the per-disc reduction, the parallel linear solvers, converged to 1e-14):
the tolerances are 1e-9 of the grain size and 1e-9 of the loads."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import patch_values, read_csv  # noqa: E402
from ddatest import check, check_same_coupled_run, finish  # noqa: E402

serial, parallel, latest, restart = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
d = 2e-4
check_same_coupled_run(serial, parallel, d)
for t in ("0.025", latest):
    ds_, dp = read_csv(os.path.join(serial, t, "discs.csv")), read_csv(os.path.join(parallel, t, "discs.csv"))
    e = max(max(abs(a[k] - b[k]) for k in ("x", "y")) for a, b in zip(ds_, dp)) / d
    ev = max(max(abs(a["vx"] - b["vx"]), abs(a["vy"] - b["vy"]), abs(a["omega"] - b["omega"]) * 0.5 * d) for a, b in zip(ds_, dp))
    vScale = max(max(abs(a["vx"]), abs(a["vy"])) for a in ds_) or 1.0
    check(f"sameDiscs_t{t}", len(ds_) == len(dp) == 11 and e < 1e-9 and ev < 1e-9 * vScale,
          f"max |x difference| {e:.1e} d, max velocity difference {ev / vScale:.1e} of {vScale:.3g} m/s")
gs, gp = read_csv(os.path.join(serial, latest, "grainForces.csv")), read_csv(os.path.join(parallel, latest, "grainForces.csv"))
eF = max(max(abs(a[k] - b[k]) for k in ("Fx", "Fy")) / max(abs(a["Fx"]), 1e-300) for a, b in zip(gs, gp))
check("sameGrainLoads", len(gs) == len(gp) and eF < 1e-9, f"{len(gs)} loaded grains, max rel load difference {eF:.1e}")
ts = patch_values(os.path.join(serial, latest, "wallShearStress"), "bed", 40)
tp = patch_values(os.path.join(parallel, latest, "wallShearStress"), "bed", 40)
eT = max(abs(a[0] - b[0]) for a, b in zip(ts, tp)) / max(abs(a[0]) for a in ts)
check("sameBedShear", eT < 1e-10, f"max rel difference of the reconstructed bed shear {eT:.1e}")
check("ranMpi", os.path.isdir(os.path.join(parallel, "processor1")) and
      not os.path.exists(os.path.join(parallel, "processor0", latest, "discs.csv")),
      "2 ranks; discs written once, into the case folder")
dr = read_csv(os.path.join(restart, latest, "discs.csv"))
ds_ = read_csv(os.path.join(serial, latest, "discs.csv"))
e = max(max(abs(a[k] - b[k]) for k in ("x", "y")) for a, b in zip(ds_, dr)) / d
check("parallelRestart", len(dr) == 11 and e < 1e-9,
      f"2 ranks, stopped at 0.025 s and continued: max |x difference| to the serial run {e:.1e} d")
finish()
