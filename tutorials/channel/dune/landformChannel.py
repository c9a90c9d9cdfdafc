#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
"""landformChannel.py: a 2D channel whose bottom follows a heap of discs.

Reads <case>/constant/discs.csv (the columns of src/dda/src/io/DiscIo.cpp: id, x,
y, ..., d, fixed, ...; only x, y and d are used) and writes
<case>/system/blockMeshDict: a channel one cell thick (front and back
`empty`) whose bottom patch `bed` (a wall) lies on the heap.

The bed line is what moveBed moves (docs/coupling.md, "Bed-mesh motion"):
the upper envelope of the discs, H(x) = max_i y_i + sqrt(r_i^2 - (x - x_i)^2),
averaged over a window of width w as the solver does it (16 samples at
x + w((k + 1/2)/16 - 1/2), samples beyond the discs left out of the sum),
and never below the flat level y_flat (default: the top of the lowest row
of discs, i.e. of the base row). Where it is above y_flat is the heap; its
first and last such points are the toes, its highest point the crest.
The bed normal is +y (gravity along -y) and the flow along +x.

Blocks (the top is flat at y_flat + depth):
    upstream flat | toe -> crest | crest -> toe | downstream flat
The two heap blocks have the bed as a polyLine through the smoothed envelope
(points every dx/4); the flat blocks are graded along x from dxFlat at the
ends to dx at the toes. Across the depth every vertical block edge is
graded geometrically so that its first cell at the bed is dyBed tall
(edgeGrading, so the shallower columns over the crest keep the same wall
cell). The heap must be a single hump (one crest): the bedforms of
createLandform.

Patches: bed (wall), top (symmetryPlane by default: an open channel),
inlet/outlet (cyclic by default, or patch), frontAndBack (empty).

Usage:
    landformChannel.py CASE [options]
Options (a LENGTH is metres, or heap heights with the suffix h, e.g. 4h;
the heap height h is from y_flat to the crest of the smoothed bed):
    --depth LENGTH       channel depth above the flat bed (default 4h)
    --upstream LENGTH    flat bed before the upstream toe (default 5h)
    --downstream LENGTH  flat bed after the downstream toe (default 8h)
    --dx LENGTH          cell length along the heap (default d, the largest
                         diameter)
    --dxFlat LENGTH      cell length at the inlet and outlet (default 2 dx)
    --dyBed LENGTH       wall-cell height at the bed (default d)
    --ny N               cells across the depth (default 30)
    --thickness LENGTH   cell size in z (default dx)
    --smoothing LENGTH   averaging width w (default: coupling smoothingWidth
                         of CASE/constant/ddaProperties, else d, as moveBed)
    --flat LENGTH        flat-bed level y_flat in metres (default: the top of
                         the lowest row)
    --ends cyclic|patch  inlet/outlet type (default cyclic)
    --top symmetryPlane|wall|patch   top patch type (default symmetryPlane)
    --summary            print the geometry (toes, crest, height, cells)
Standard library only (no numpy needed); the O(samples x discs) envelope is a
fraction of a second for a few thousand discs.
"""
import argparse
import csv
import math
import os
import re
import sys


def read_discs(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    if not rows:
        sys.exit(f"landformChannel: no discs in {path}")
    try:
        return [(float(r["x"]), float(r["y"]), 0.5 * float(r["d"])) for r in rows]
    except KeyError as e:
        sys.exit(f"landformChannel: {path} has no column {e}")


def case_smoothing(case, d):
    """The case's coupling smoothingWidth (moveBed's default: the largest
    diameter), so that the bed line is the one moveBed displaces."""
    path = os.path.join(case, "constant", "ddaProperties")
    if os.path.isfile(path):
        text = re.sub(r"//[^\n]*", "", open(path).read())
        m = re.search(r"\bsmoothingWidth\s+([0-9.eE+-]+)\s*;", text)
        if m:
            return float(m.group(1))
    return d


class Envelope:
    """Upper envelope of the discs seen from +y, and its window average."""

    def __init__(self, discs, width):
        self.discs = sorted(discs)
        self.width = width
        self.rmax = max(r for _, _, r in discs)
        self.xs = [x for x, _, _ in self.discs]

    def height(self, x):
        """H(x), or None where no disc spans x."""
        import bisect
        lo = bisect.bisect_left(self.xs, x - self.rmax)
        hi = bisect.bisect_right(self.xs, x + self.rmax)
        best = None
        for xi, yi, ri in self.discs[lo:hi]:
            u = ri * ri - (x - xi) ** 2
            if u >= 0:
                h = yi + math.sqrt(u)
                if best is None or h > best:
                    best = h
        return best

    def smoothed(self, x):
        """As bedMotion.C: (1/16) sum of the finite samples in the window."""
        m = 16
        total = 0.0
        found = False
        for k in range(m):
            h = self.height(x + self.width * ((k + 0.5) / m - 0.5))
            if h is not None:
                total += h
                found = True
        return total / m if found else None


def block_mesh_header(note):
    """The banner and FoamFile header of a system/blockMeshDict this script
    (or precursor.py) writes; note says what it is."""
    return f"""/*--------------------------------*- C++ -*----------------------------------*\\
  ddaFoam: {note}
\\*---------------------------------------------------------------------------*/
FoamFile
{{
    version     2.0;
    format      ascii;
    class       dictionary;
    object      blockMeshDict;
}}
"""


def grading(length, n, first):
    """Expansion ratio (last/first) of n geometric cells over length whose
    first cell is `first`; 1 when uniform cells are already that small."""
    if n == 1 or first * n >= length:
        return 1.0
    f = lambda q: first * (q ** n - 1) / (q - 1) - length
    lo, hi = 1.0 + 1e-12, 2.0
    while f(hi) < 0:
        hi *= 2
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0:
            lo = mid
        else:
            hi = mid
    return (0.5 * (lo + hi)) ** (n - 1)


def cells_graded(length, a, b):
    """Cell count for cells going from size a to size b over length."""
    return max(1, int(math.ceil(2 * length / (a + b))))


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case")
    p.add_argument("--depth", default="4h")
    p.add_argument("--upstream", default="5h")
    p.add_argument("--downstream", default="8h")
    p.add_argument("--dx")
    p.add_argument("--dxFlat")
    p.add_argument("--dyBed")
    p.add_argument("--ny", type=int, default=30)
    p.add_argument("--thickness")
    p.add_argument("--smoothing")
    p.add_argument("--flat", type=float)
    p.add_argument("--ends", choices=("cyclic", "patch"), default="cyclic")
    p.add_argument("--top", choices=("symmetryPlane", "wall", "patch"), default="symmetryPlane")
    p.add_argument("--summary", action="store_true")
    a = p.parse_args()

    discs = read_discs(os.path.join(a.case, "constant", "discs.csv"))
    d = 2 * max(r for _, _, r in discs)

    def metres(text, h=None):
        if text.endswith("h"):
            if h is None:
                sys.exit("landformChannel: a length in heap heights before the heap is known")
            return float(text[:-1]) * h
        return float(text)

    w = metres(a.smoothing) if a.smoothing else case_smoothing(a.case, d)
    env = Envelope(discs, w)
    ymin = min(y for _, y, _ in discs)
    yflat = a.flat if a.flat is not None else max(y + r for _, y, r in discs if y - ymin < 1e-9 * d)
    dx = metres(a.dx) if a.dx else d

    # the smoothed bed on a fine grid over the discs' extent
    xlo = min(x - r for x, _, r in discs) - w
    xhi = max(x + r for x, _, r in discs) + w
    step = min(dx, d) / 8
    n = int(math.ceil((xhi - xlo) / step))
    grid = [xlo + i * (xhi - xlo) / n for i in range(n + 1)]
    bed = [env.smoothed(x) for x in grid]
    above = [i for i, b in enumerate(bed) if b is not None and b > yflat + 1e-9 * d]
    if not above:
        sys.exit("landformChannel: the discs never rise above the flat level %g m" % yflat)
    iToeUp, iToeDown = above[0] - 1, above[-1] + 1
    top = max(bed[i] for i in above)
    plateau = [i for i in above if bed[i] >= top - 1e-9 * d]
    iCrest = plateau[len(plateau) // 2]   # the middle of a flat top (two top discs)
    # toes where the smoothed bed crosses y_flat (linear between grid points)
    def crossing(i, j):
        bi = yflat if bed[i] is None else bed[i]
        bj = bed[j]
        return grid[i] + (grid[j] - grid[i]) * (yflat - bi) / (bj - bi) if bj != bi else grid[i]
    xToeUp = crossing(iToeUp, iToeUp + 1)
    xToeDown = crossing(iToeDown, iToeDown - 1)
    xCrest, yCrest = grid[iCrest], bed[iCrest]
    h = yCrest - yflat

    depth = metres(a.depth, h)
    up = metres(a.upstream, h)
    down = metres(a.downstream, h)
    dxFlat = metres(a.dxFlat, h) if a.dxFlat else 2 * dx
    dyBed = metres(a.dyBed, h) if a.dyBed else d
    thick = metres(a.thickness, h) if a.thickness else dx
    ytop = yflat + depth
    if depth <= h:
        sys.exit(f"landformChannel: depth {depth:g} m is not above the heap height {h:g} m")

    def bedAt(x):
        b = env.smoothed(x)
        return yflat if b is None else max(b, yflat)

    xs = [xToeUp - up, xToeUp, xCrest, xToeDown, xToeDown + down]
    ys = [yflat, yflat, yCrest, yflat, yflat]
    lengths = [xs[i + 1] - xs[i] for i in range(4)]
    nx = [cells_graded(lengths[0], dxFlat, dx),
          max(1, int(math.ceil(lengths[1] / dx))),
          max(1, int(math.ceil(lengths[2] / dx))),
          cells_graded(lengths[3], dx, dxFlat)]
    gx = [dx / dxFlat, 1, 1, dxFlat / dx]
    gy = [grading(ytop - y, a.ny, dyBed) for y in ys]

    # vertices: bottom row 0..4, top row 5..9, then the same at z = thick
    verts = [(x, y, 0) for x, y in zip(xs, ys)] + [(x, ytop, 0) for x in xs]
    verts += [(x, y, thick) for x, y, _ in verts]
    nv = 10

    def hexOf(i):
        return (i, i + 1, i + 6, i + 5, i + nv, i + 1 + nv, i + 6 + nv, i + 5 + nv)

    blocks = []
    for i in range(4):
        blocks.append("    hex (%s) (%d %d 1) edgeGrading (%s)" % (
            " ".join(map(str, hexOf(i))), nx[i], a.ny,
            " ".join(["%.12g" % gx[i]] * 4 + ["%.12g" % v for v in (gy[i], gy[i + 1], gy[i + 1], gy[i])]
                     + ["1"] * 4)))

    edges = []
    for i in (1, 2):   # the heap blocks: bed polyLines from toe to crest and crest to toe
        x0, x1 = xs[i], xs[i + 1]
        m = max(2, int(math.ceil(4 * (x1 - x0) / dx)))
        pts = [(x0 + (x1 - x0) * k / m) for k in range(1, m)]
        for z, off in ((0, 0), (thick, nv)):
            edges.append("    polyLine %d %d\n    (\n%s\n    )" % (
                i + off, i + 1 + off, "\n".join("        (%.12g %.12g %.12g)" % (x, bedAt(x), z) for x in pts)))

    faces = {
        "bed": " ".join("(%d %d %d %d)" % (i, i + 1, i + 1 + nv, i + nv) for i in range(4)),
        "top": " ".join("(%d %d %d %d)" % (i + 5, i + 5 + nv, i + 6 + nv, i + 6) for i in range(4)),
        "inlet": "(0 %d %d 5)" % (nv, 5 + nv),
        "outlet": "(4 9 %d %d)" % (9 + nv, 4 + nv),
        "frontAndBack": " ".join("(%d %d %d %d)" % (i, i + 5, i + 6, i + 1) for i in range(4)) + " "
                        + " ".join("(%d %d %d %d)" % (i + nv, i + 1 + nv, i + 6 + nv, i + 5 + nv) for i in range(4)),
    }
    if a.ends == "cyclic":
        inlet = "    inlet   { type cyclic; neighbourPatch outlet; faces (%s); }" % faces["inlet"]
        outlet = "    outlet  { type cyclic; neighbourPatch inlet;  faces (%s); }" % faces["outlet"]
    else:
        inlet = "    inlet   { type patch; faces (%s); }" % faces["inlet"]
        outlet = "    outlet  { type patch; faces (%s); }" % faces["outlet"]

    cmd = " ".join(os.path.basename(s) if i == 0 else s for i, s in enumerate(sys.argv))
    text = block_mesh_header("a channel over a heap of discs, written by landformChannel.py") + f"""// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// {cmd}
// {len(discs)} discs of d = {d:.6g} m; bed = their upper envelope averaged over
// {w:.6g} m, not below y_flat = {yflat:.9g} m. Toes x = {xToeUp:.6g}, {xToeDown:.6g} m;
// crest x = {xCrest:.6g} m, y = {yCrest:.9g} m (heap height h = {h:.6g} m).
// Depth {depth:.6g} m, upstream {up:.6g} m, downstream {down:.6g} m; cells
// {nx} x {a.ny} (first cell at the bed {dyBed:.3g} m).

scale   1;

vertices
(
{chr(10).join("    (%.12g %.12g %.12g)" % v for v in verts)}
);

blocks
(
{chr(10).join(blocks)}
);

edges
(
{chr(10).join(edges)}
);

boundary
(
    bed     {{ type wall; faces ({faces["bed"]}); }}
    top     {{ type {a.top}; faces ({faces["top"]}); }}
{inlet}
{outlet}
    frontAndBack {{ type empty; faces ({faces["frontAndBack"]}); }}
);

// ************************************************************************* //
"""
    with open(os.path.join(a.case, "system", "blockMeshDict"), "w") as f:
        f.write(text)
    if a.summary:
        print(f"landformChannel: {len(discs)} discs, d = {d:g} m, toes {xToeUp:.6g} {xToeDown:.6g} m, "
              f"crest ({xCrest:.6g}, {yCrest:.6g}) m, h = {h:.6g} m, depth {depth:.6g} m, "
              f"length {xs[-1] - xs[0]:.6g} m, cells {sum(nx)} x {a.ny} = {sum(nx) * a.ny}")


if __name__ == "__main__":
    main()
