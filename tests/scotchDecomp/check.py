#!/usr/bin/env python3
"""The scotch decomposition of tests/scotchDecomp: the cells of the 2 ranks
(cellProcAddressing: every cell of the serial mesh on exactly one rank, the
larger rank within 5 % of the mean) and the 2-rank run against the serial
one: same sub-step counts, and the loose grain's trajectory, loads and the
reconstructed bed shear equal to round-off (the runs differ only in the
order of floating-point sums: the per-disc reduction and the parallel
linear solvers, converged to 1e-14).
    check.py SERIAL PARALLEL LATEST_TIME LIBSCOTCHDECOMP"""
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from foamio import patch_values, read_csv  # noqa: E402
from ddatest import check, check_same_coupled_run, finish  # noqa: E402

serial, parallel, latest, lib = sys.argv[1:5]
d = 2e-4


def label_list(path):
    """An ascii labelList file (the count, then the labels in brackets)."""
    text = open(path).read()
    body = text[text.index("// * *"):]
    body = body[body.index("\n"):]
    m = re.search(r"(\d+)\s*\(", body)
    n = int(m.group(1))
    vals = [int(v) for v in body[m.end():body.index(")", m.end())].split()]
    if len(vals) != n:
        raise ValueError(f"{path}: {len(vals)} labels, header says {n}")
    return vals


def n_cells(case):
    text = open(os.path.join(case, "constant", "polyMesh", "owner")).read()
    return int(re.search(r"nCells:\s*(\d+)", text).group(1))


check("scotchLibrary", "decompose" in lib and os.path.isfile(lib),
      f"decomposePar loads libscotchDecomp.so from {lib}")
log = open(os.path.join(parallel, "log.decomposePar")).read()
check("methodScotch", "Selecting decompositionMethod scotch" in log, "decomposePar selected scotch")

cells = [label_list(os.path.join(parallel, f"processor{k}", "constant", "polyMesh", "cellProcAddressing"))
         for k in range(2)]
total = n_cells(serial)
union = sorted(c for rank in cells for c in rank)
check("everyCellOnce", union == list(range(total)),
      f"{len(cells[0])} + {len(cells[1])} cells of {total}, each on one rank")
mean = total / 2
imbalance = max(len(c) for c in cells) / mean - 1
check("balanced", min(len(c) for c in cells) > 0 and imbalance < 0.05,
      f"largest rank {100 * imbalance:.2f} % above the mean {mean:g} cells")


check_same_coupled_run(serial, parallel, d)
ds_ = read_csv(os.path.join(serial, latest, "discs.csv"))
dp = read_csv(os.path.join(parallel, latest, "discs.csv"))
e = max(max(abs(a[k] - b[k]) for k in ("x", "y")) for a, b in zip(ds_, dp)) / d
check("sameDiscs", len(ds_) == len(dp) == 11 and e < 1e-9, f"t = {latest}: max |x difference| {e:.1e} d")
gs = read_csv(os.path.join(serial, latest, "grainForces.csv"))
gp = read_csv(os.path.join(parallel, latest, "grainForces.csv"))
eF = max(max(abs(a[k] - b[k]) for k in ("Fx", "Fy")) / max(abs(a["Fx"]), 1e-300) for a, b in zip(gs, gp))
check("sameGrainLoads", len(gs) == len(gp) > 0 and eF < 1e-9,
      f"{len(gs)} loaded grains, max rel load difference {eF:.1e}")
ts = patch_values(os.path.join(serial, latest, "wallShearStress"), "bed", 40)
tp = patch_values(os.path.join(parallel, latest, "wallShearStress"), "bed", 40)
eT = max(abs(a[0] - b[0]) for a, b in zip(ts, tp)) / max(abs(a[0]) for a in ts)
check("sameBedShear", len(ts) == len(tp) and eT < 1e-10,
      f"max rel difference of the reconstructed bed shear {eT:.1e}")
finish()
