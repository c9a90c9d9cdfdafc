#!/usr/bin/env python3
"""Groups `perf report --no-children --stdio --sort symbol` output (stdin) into the stages of
the explicit step (ExplicitIntegrator.hpp, ContactPass.hpp), or with --implicit of the
energy-consistent step (EnergyConsistentIntegrator.cpp), and prints their shares.

    perf report ... | profileShares.py N [--implicit]
"""
import re
import sys

STAGES = [
    ("broad phase (cell grid, every step)", r"BroadPhase|cellCoord|cellHash|introsort|insertion_sort|__unguarded"),
    ("narrow phase (gap, normal)", r"discDiscGeometry|discWallGeometry|hypot"),
    ("contact pass (history merge, law, budget)", r"updateContacts|evaluatePenaltyCoulomb|contactEffectiveMass|vector<dda::Contact"),
    ("force sum", r"accumulateForces|weightX|weightY"),
    ("kick/drift, stable-step check", r"ExplicitIntegrator::step|explicitCriticalStep|ExplicitIntegrator::stableStep"),
    ("energy budget (every step)", r"updateEnergy"),
    ("set-up, output", r"makeHexPile|World::World|evaluateContacts|printf|fprintf|_IO_|vfprintf"),
    ("kernel", r"\[k\]"),
]

IMPLICIT = [
    ("Newton assembly: Jacobian (lambda, finite differences of the per-pair force)", r"lambda\(Eigen::Matrix<double, -1, 1, 0, -1, 1> const&, Eigen::SparseMatrix"),
    ("Newton assembly: residual (lambda)", r"lambda\(Eigen::Matrix<double, -1, 1, 0, -1, 1> const&, Eigen::Matrix"),
    ("per-pair discrete-gradient force (residual + Jacobian)", r"evaluatePair|pointPair|discDiscNormal|tangentialStep|penalty|normalDampingStep|tangentialIncrement|dg::"),
    ("sparse matrix build (triplets, conversion)", r"Triplet|SparseMatrix<double, 0, int>::operator=|setFromTriplets|set_from_triplets"),
    ("linear solve (BiCGSTAB / SparseLU)", r"bicgstab|SparseLU|IncompleteLUT|DiagonalPreconditioner|sparse_time_dense|SparseLUImpl"),
    ("broad phase, contact list", r"BroadPhase|ContactList|updateContacts|introsort"),
    ("kernel (page faults of re-allocated buffers, ...)", r"\[k\]"),
]
if "--implicit" in sys.argv:
    STAGES = IMPLICIT
    sys.argv.remove("--implicit")
shares = {name: 0.0 for name, _ in STAGES}
other = 0.0
for line in sys.stdin:
    m = re.match(r"\s*([0-9.]+)%\s+(.*)$", line)
    if not m:
        continue
    pct, sym = float(m.group(1)), m.group(2)
    for name, pat in STAGES:
        if re.search(pat, sym):
            shares[name] += pct
            break
    else:
        other += pct
n = sys.argv[1] if len(sys.argv) > 1 else "?"
print(f"# profile, N = {n} discs (perf, share of samples):")
for name, _ in STAGES:
    print(f"#   {name:78s} {shares[name]:5.1f} %")
print(f"#   {'other':78s} {other:5.1f} %")
