#!/usr/bin/env python3
"""Turns a copy of tutorials/channel/singleGrain into the coupled run of one
polygon grain: the loose disc replaced by a regular N-gon of the same area
(equivalent diameter d_eq = sqrt(4 A/pi) = d = 0.2 mm), a face down, seated
on the same two fixed grains of the row (x = 0.9 and 1.1 mm); the lid ramps the
bed u* linearly between two multiples of the disc's u*_cr.
The channel's ends are open (patches: U zeroGradient, p 0), not cyclic: a
scene with polygons is not periodic (dda::World refuses a period with
polygons); plane Couette flow satisfies both conditions. A floor wall one
grain below the row catches a grain that rolls off its end.
    makeCase.py CASE SIDES MU FROM TO ENDTIME DELTAT
FROM, TO: u*/u*_cr at t = 0 and at ENDTIME; MU the contact friction.
Prints nothing (vertices() gives the seated polygon)."""
import math
import os
import re
import sys

D, RHO, H, NU = 2e-4, 2650.0, 5e-4, 1e-6
R_BED, Y_BED = 1e-4, -0.00027320508075688772     # the fixed row (constant/discs.csv)
X_PAIR = (0.9e-3, 1.1e-3)                         # the pocket: discs 4 and 5


def segment_distance(px, py, ax, ay, bx, by):
    """Distance of the point p to the segment ab."""
    ex, ey = bx - ax, by - ay
    t = max(0.0, min(1.0, ((px - ax) * ex + (py - ay) * ey) / (ex * ex + ey * ey)))
    return math.hypot(px - ax - t * ex, py - ay - t * ey)


def vertices(sides):
    """World vertices (ccw) of the regular N-gon of area pi d^2/4, a face down,
    centred over the pocket of X_PAIR and seated on its two discs with zero
    overlap (bisection on the centroid height to 1e-15 m: the contact forces
    build up in the first milliseconds of the run, 2e-4 d of settling).
    Returns (vertices, centroid, circumradius)."""
    n = sides
    area = 0.25 * math.pi * D * D
    R = math.sqrt(2 * area / (n * math.sin(2 * math.pi / n)))
    xc = 0.5 * (X_PAIR[0] + X_PAIR[1])
    phase = [-0.5 * math.pi + math.pi / n + 2 * math.pi * k / n for k in range(n)]
    local = [(R * math.cos(a), R * math.sin(a)) for a in phase]

    def gap(yc):   # smallest distance disc surface - polygon (the discs lie below it)
        v = [(xc + x, yc + y) for x, y in local]
        return min(segment_distance(xd, Y_BED, *v[k], *v[(k + 1) % n]) - R_BED
                   for xd in X_PAIR for k in range(n))
    lo, hi = Y_BED, Y_BED + 2 * D
    while hi - lo > 1e-15:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if gap(mid) < 0 else (lo, mid)
    yc = hi
    return [(xc + x, yc + y) for x, y in local], (xc, yc), R


def substitute(path, *subs, flags=0):
    """Every match of each (pattern, replacement) of subs, in turn, in the file path."""
    text = open(path).read()
    for pattern, repl in subs:
        text = re.sub(pattern, repl, text, flags=flags)
    open(path, "w").write(text)


def open_ends(path, inlet, outlet):
    """The inlet { } and outlet { } entries of the file path replaced."""
    substitute(path, (r"inlet\s*\{[^}]*\}", inlet), (r"outlet\s*\{[^}]*\}", outlet))


def write(case, sides, mu, uFrom, uTo, endTime, deltaT):
    sys.path.insert(0, os.path.join(os.environ["DDAFOAM_PROJECT_DIR"], "tutorials", "channel", "singleGrain"))
    import onset
    uCr = onset.critical_ustar()
    # the mesh: open ends
    open_ends(os.path.join(case, "system", "blockMeshDict"),
              "inlet   { type patch; faces ((0 4 7 3)); }", "outlet  { type patch; faces ((1 2 6 5)); }")
    # the flow: the lid from u* = uFrom u*_cr to uTo u*_cr (U_lid = u*^2 H/nu), linear in u*
    path = os.path.join(case, "0.orig", "U")
    rows = 20
    table = "\n".join(
        f"            ({float(endTime) * k / rows:.10g} ({(uCr * (uFrom + (uTo - uFrom) * k / rows)) ** 2 * H / NU:.10g} 0 0))"
        for k in range(rows + 1))
    substitute(path, (r"uniformValue\s+table\s*\(.*?\n\s*\);",
                      "uniformValue    table\n        (\n" + table + "\n        );"), flags=re.S)
    open_ends(path, "inlet        { type zeroGradient; }", "outlet       { type zeroGradient; }")
    open_ends(os.path.join(case, "0.orig", "p"), "inlet        { type fixedValue; value uniform 0; }",
              "outlet       { type fixedValue; value uniform 0; }")
    # the grains: the fixed row, and the polygon
    path = os.path.join(case, "constant", "discs.csv")
    lines = open(path).read().splitlines()
    open(path, "w").write("\n".join(l for l in lines if not l.endswith(",0")) + "\n")
    verts, _, _ = vertices(sides)
    path = os.path.join(case, "constant", "ddaProperties")
    text = open(path).read()
    text = re.sub(r"contact\s*\{[^}]*\}", f"contact         {{ kn 1; kt 1; mu {mu}; normalDamping 0.3; }}", text)
    vtext = " ".join(f"({x:.17g} {y:.17g})" for x, y in verts)
    # a floor under the row, far beyond the channel's ends: a grain that rolls off the end of
    # the row lands there instead of falling for ever
    floor = f"walls           ( floor {{ start (-0.05 {Y_BED - 2 * R_BED:.17g}); end (0.05 {Y_BED - 2 * R_BED:.17g}); }} );"
    text = text.replace("fluidForces",
                        f"polygons        ( {{ vertices ({vtext}); rho {RHO:g}; fixed no; }} );\n{floor}\n\nfluidForces", 1)
    open(path, "w").write(text)
    substitute(os.path.join(case, "system", "controlDict"),
               *[(rf"^{key}\s+[^;]*;", f"{key} {value};")
                 for key, value in (("endTime", endTime), ("deltaT", deltaT), ("writeInterval", "0.1"))],
               flags=re.M)


if __name__ == "__main__":
    a = sys.argv[1:]
    write(a[0], int(a[1]), a[2], float(a[3]), float(a[4]), a[5], a[6])
