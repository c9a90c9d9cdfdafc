#!/usr/bin/env python3
"""The resting-heap scene of tests/benchmarks/peerComparison.sh, shared by the three codes.

    pile.py params  KN KT MU ZETA D RHO DTFRAC   -> shell assignments (eval'd by the script)
    pile.py data    NBASE D RHO FILE [EPS SEED]  -> LAMMPS/LIGGGHTS data file (atom_style sphere);
                                                    EPS > 0 moves the free grains by uniform
                                                    random amounts in [-EPS, EPS] d (the
                                                    generator of peerComparisonBench perturb=)
    pile.py case    NBASE D RHO KN KT MU ZETA DT STEPS DIR
                                                 -> a ddaSolver case folder of the same scene
                                                    (constant/discs.csv, ddaProperties,
                                                    system/controlDict: STEPS steps of DT, the
                                                    state written once, after the last step)
    pile.py analyse NBASE D RHO FILE             -> "maxDisp/d KE" of a final-state file
    pile.py compare NBASE D RHO REF FILE         -> "maxErr/d relErr": largest distance of a
                                                    grain from its place in REF, over d and
                                                    over REF's largest displacement

Geometry (dda::makeHexPile, src/dda/include/dda/HexPile.hpp): row r = 0..nBase-1 has
nBase - r discs at x = (r/2 + j) d, y = d/2 + r d sqrt(3)/2; row 0 is fixed. The order of the
discs (row by row, left to right) is the id order in every code (id = index + 1).

Grains are spheres (the library's particleShape sphere, LAMMPS/LIGGGHTS atom_style sphere):
m = rho pi d^3/6, I = m d^2/10.

Damping: the library's c = 2 zeta sqrt(kn m_eff) (ContactLaw.hpp) with m_eff = m/2 between two
free grains and m_eff = m between a free grain and a fixed base grain. Both peers are given the
absolute coefficient c [N s/m] per type pair (type 1 free, type 2 base), so that the three codes
apply the same c to every contact whatever their own m_eff convention is.

Time step: dt = DTFRAC x the contact time t_c = pi sqrt(m_eff/kn) of two free grains
(undamped), in all three codes.
"""
import math
import sys


def params(kn, kt, mu, zeta, d, rho, dtfrac):
    m = rho*math.pi*d**3/6.0
    meff_free, meff_base = 0.5*m, m
    tc = math.pi*math.sqrt(meff_free/kn)
    out = {
        "MASS": m,
        "TC": tc,
        "DT": dtfrac*tc,
        "CFREE": 2.0*zeta*math.sqrt(kn*meff_free),   # free-free pairs [N s/m]
        "CBASE": 2.0*zeta*math.sqrt(kn*meff_base),   # free-base pairs [N s/m]
        "SKIN": 0.1*d,   # = the library's broadPhaseMargin (0.1) x d_max
        # LAMMPS gran/hooke/history: damping m_eff gamma_n v_n (in.lammps)
        "GAMMAN": 2.0*zeta*math.sqrt(kn*meff_free)/meff_free,
        "MBASE": m/(math.sqrt(2.0) - 1.0),
    }
    for k, v in out.items():
        print(f"{k}={v:.17g}")


def positions(nbase, d):
    dy = 0.5*math.sqrt(3.0)*d
    for r in range(nbase):
        for j in range(nbase - r):
            yield (0.5*r + j)*d, 0.5*d + r*dy, r == 0


class Lcg:
    """64-bit LCG (Knuth's MMIX constants), top 53 bits -> [-1, 1): the same numbers as
    peerComparisonBench's perturb= in C++."""
    def __init__(self, seed):
        self.state = seed % 2**64

    def uniform(self):
        self.state = (self.state*6364136223846793005 + 1442695040888963407) % 2**64
        return 2.0*(self.state >> 11)*2.0**-53 - 1.0


def data(nbase, d, rho, path, eps=0.0, seed=1):
    pts = list(positions(nbase, d))
    if eps > 0.0:
        rng = Lcg(seed)
        moved = []
        for x, y, fixed in pts:
            if not fixed:
                ux = rng.uniform()
                uy = rng.uniform()
                x, y = x + eps*d*ux, y + eps*d*uy
            moved.append((x, y, fixed))
        pts = moved
    xmax = nbase*d
    ymax = nbase*d
    with open(path, "w") as f:
        f.write(f"resting hexagonal pile, nBase {nbase}, d {d}\n\n")
        f.write(f"{len(pts)} atoms\n2 atom types\n\n")
        f.write(f"{-2*d:.17g} {xmax + 2*d:.17g} xlo xhi\n")
        f.write(f"{-2*d:.17g} {ymax + 2*d:.17g} ylo yhi\n")
        f.write(f"{-d:.17g} {d:.17g} zlo zhi\n\n")
        f.write("Atoms # sphere: id type diameter density x y z\n\n")
        for i, (x, y, fixed) in enumerate(pts):
            f.write(f"{i + 1} {2 if fixed else 1} {d:.17g} {rho:.17g} {x:.17g} {y:.17g} 0\n")


def case(nbase, d, rho, kn, kt, mu, zeta, dt, steps, folder):
    """ddaSolver's half of the scene: spheres, base row fixed, the library's damping ratio
    zeta (the same absolute c as the peers are given), no walls, no fluid."""
    import os
    for sub in ("constant", "system"):
        os.makedirs(os.path.join(folder, sub), exist_ok=True)
    with open(os.path.join(folder, "constant", "discs.csv"), "w") as f:
        f.write("x,y,d,fixed\n")
        for x, y, fixed in positions(nbase, d):
            f.write(f"{x:.17g},{y:.17g},{d:.17g},{1 if fixed else 0}\n")
    head = "FoamFile { version 2.0; format ascii; class dictionary; object %s; }\n"
    with open(os.path.join(folder, "constant", "ddaProperties"), "w") as f:
        f.write(head % "ddaProperties")
        f.write("particleShape sphere;\ngravity (0 -9.81);\nintegrator explicit;\n")
        f.write(f"contact {{ kn {kn!r}; kt {kt!r}; mu {mu!r}; normalDamping {zeta!r}; }}\n")
        f.write(f'discs {{ file "constant/discs.csv"; rho {rho!r}; }}\n')
    with open(os.path.join(folder, "system", "controlDict"), "w") as f:
        f.write(head % "controlDict")
        f.write("application ddaSolver;\nstartFrom startTime;\nstartTime 0;\nstopAt endTime;\n")
        f.write(f"endTime {dt*steps!r};\ndeltaT {dt!r};\n")
        f.write(f"writeControl timeStep;\nwriteInterval {max(steps, 1)};\n")
        f.write("writeFormat ascii;\nwritePrecision 17;\ntimeFormat general;\ntimePrecision 17;\n")


def read_state(path):
    state = {}
    with open(path) as f:
        for line in f:
            w = line.split()
            if len(w) >= 6 and w[0].isdigit():
                state[int(w[0]) - 1] = tuple(float(v) for v in w[1:6])
    return state


def compare(nbase, d, ref, path):
    start = list(positions(nbase, d))
    a, b = read_state(ref), read_state(path)
    if len(a) != len(start) or len(b) != len(start):
        print("nan nan")
        return
    err = max(math.hypot(b[i][0] - a[i][0], b[i][1] - a[i][1]) for i in a)
    disp = max(math.hypot(a[i][0] - start[i][0], a[i][1] - start[i][1]) for i in a)
    print(f"{err/d:.6e} {err/disp if disp > 0 else float('nan'):.6e}")


def analyse(nbase, d, rho, path):
    """Largest displacement / d of any grain from its start, and the kinetic energy
    (translational + rotational, free grains) [J], from a file of lines
    'id x y vx vy omega' (comment lines and LAMMPS dump headers are skipped)."""
    start = list(positions(nbase, d))
    m = rho*math.pi*d**3/6.0
    inertia = m*d*d/10.0
    seen = 0
    maxdisp = 0.0
    ke = 0.0
    finite = True
    with open(path) as f:
        for line in f:
            w = line.split()
            if len(w) < 6 or not w[0].isdigit():
                continue
            i = int(w[0]) - 1
            x, y, vx, vy, om = (float(v) for v in w[1:6])
            x0, y0, fixed = start[i]
            finite = finite and all(math.isfinite(v) for v in (x, y, vx, vy, om))
            maxdisp = max(maxdisp, math.hypot(x - x0, y - y0)/d)
            if not fixed:
                ke += 0.5*m*(vx*vx + vy*vy) + 0.5*inertia*om*om
            seen += 1
    if seen != len(start) or not finite:
        print(f"nan nan  # {path}: {seen} of {len(start)} grains, finite={finite}")
        return
    print(f"{maxdisp:.6e} {ke:.6e}")


if __name__ == "__main__":
    cmd, a = sys.argv[1], sys.argv[2:]
    if cmd == "params":
        params(*(float(v) for v in a))
    elif cmd == "data":
        data(int(a[0]), float(a[1]), float(a[2]), a[3],
             float(a[4]) if len(a) > 4 else 0.0, int(a[5]) if len(a) > 5 else 1)
    elif cmd == "case":
        case(int(a[0]), *(float(v) for v in a[1:8]), int(a[8]), a[9])
    elif cmd == "analyse":
        analyse(int(a[0]), float(a[1]), float(a[2]), a[3])
    elif cmd == "compare":
        compare(int(a[0]), float(a[1]), a[3], a[4])
    else:
        sys.exit(f"pile.py: unknown command {cmd}")
