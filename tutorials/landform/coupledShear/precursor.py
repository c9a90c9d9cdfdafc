#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
# Runs under $DDAFOAM_PYTHON (etc/bashrc: a python3 with numpy and matplotlib), not
# whichever python3 comes first on PATH.
"""A developed approach flow for the heap cases (Allrun), from a precursor.

A periodic open channel over a flat bed takes about depth/u* (~3 s here) of
simulated time to develop; over a heap that is thousands of steps of a large
mesh. Instead a precursor of one column of cells (the same depth, cell
heights and patches as the heap cases' flat bed, tutorials/channel/dune/
landformChannel.py) is run to equilibrium, and its profiles of U, k, omega
and nut are put into the heap case at the same fraction of the local depth:
    eta = (y - y_bed(x))/(y_top - y_bed(x)),
y_bed(x) the bed patch under the cell (linear between bed face centres). The
heap case then only has to develop the flow around the heap.

Usage:
    precursor.py mesh PRE --depth D --ny N --dyBed B --yFlat Y
        writes PRE/system/blockMeshDict: one column, dx = 10 B wide
    precursor.py map PRE TIME CASE --top Y
        PRE/TIME/{U,k,omega,nut} and PRE/TIME/C, CASE/0/C (writeCellCentres),
        Y the flat top of both [m]
        -> CASE/0/{U,k,omega,nut} (internal fields; boundary entries kept)
Standard library only.
"""
import argparse
import bisect
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                "..", "..", "channel", "dune"))
from landformChannel import block_mesh_header, grading  # noqa: E402  (the heap cases' cell heights)

HEADER = block_mesh_header("precursor channel (written by precursor.py)")


def write_mesh(pre, depth, ny, dy_bed, y_flat):
    dx = 10 * dy_bed
    g = grading(depth, ny, dy_bed)
    y0, y1, dz = y_flat, y_flat + depth, dy_bed
    text = HEADER + f"""
convertToMeters 1;
vertices
(
    (0 {y0!r} 0) ({dx!r} {y0!r} 0) ({dx!r} {y1!r} 0) (0 {y1!r} 0)
    (0 {y0!r} {dz!r}) ({dx!r} {y0!r} {dz!r}) ({dx!r} {y1!r} {dz!r}) (0 {y1!r} {dz!r})
);
blocks ( hex (0 1 2 3 4 5 6 7) (1 {ny} 1) simpleGrading (1 {g!r} 1) );
edges ();
boundary
(
    bed          {{ type wall; faces ((0 1 5 4)); }}
    top          {{ type symmetryPlane; faces ((3 7 6 2)); }}
    inlet        {{ type cyclic; neighbourPatch outlet; faces ((0 4 7 3)); }}
    outlet       {{ type cyclic; neighbourPatch inlet; faces ((1 2 6 5)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
"""
    os.makedirs(os.path.join(pre, "system"), exist_ok=True)
    with open(os.path.join(pre, "system", "blockMeshDict"), "w") as f:
        f.write(text)


NUMBER = r"[-+0-9.eE]+"


def internal_field(path):
    """(text, start, end, values) of the internalField of an ascii field file:
    values a list of floats (scalars) or of tuples (vectors)."""
    text = open(path).read()
    m = re.search(r"internalField\s+nonuniform\s+List<(\w+)>\s*(\d+)\s*\(", text)
    if m:
        n = int(m.group(2))
        depth, i = 1, m.end()
        while depth:
            depth += {"(": 1, ")": -1}.get(text[i], 0)
            i += 1
        body = text[m.end():i - 1]
        if m.group(1) == "vector":
            values = [tuple(float(v) for v in t.split())
                      for t in re.findall(r"\(([^()]*)\)", body)]
        else:
            values = [float(v) for v in body.split()]
        end = text.index(";", i) + 1
        if len(values) != n:
            sys.exit(f"precursor.py: {path}: {len(values)} values, expected {n}")
        return text, m.start(), end, values
    m = re.search(r"internalField\s+uniform\s+(\([^)]*\)|" + NUMBER + r")\s*;", text)
    if not m:
        sys.exit(f"precursor.py: {path}: no internalField")
    v = m.group(1)
    value = tuple(float(x) for x in v.strip("()").split()) if v.startswith("(") else float(v)
    return text, m.start(), m.end(), value


def patch_values(path, patch):
    """The 'value' list of a patch in an ascii field file (face centres of C)."""
    text = open(path).read()
    m = re.search(r"\b" + patch + r"\s*\{", text)
    if not m:
        sys.exit(f"precursor.py: {path}: no patch {patch}")
    sub = text[m.end():text.index("}", m.end())]
    u = re.search(r"value\s+uniform\s+\(([^()]*)\)", sub)
    if u:
        return [tuple(float(x) for x in u.group(1).split())]
    v = re.search(r"value\s+nonuniform\s+List<vector>\s*(\d+)\s*\(", sub)
    if not v:
        sys.exit(f"precursor.py: {path}: patch {patch} has no face values")
    body = sub[v.end():]
    return [tuple(float(x) for x in t.split()) for t in re.findall(r"\(([^()]*)\)", body)]


def map_fields(pre, time, case, ytop):
    _, _, _, cpre = internal_field(os.path.join(pre, time, "C"))
    ypre = [c[1] for c in cpre]
    bed_pre = patch_values(os.path.join(pre, time, "C"), "bed")[0][1]
    order = sorted(range(len(ypre)), key=lambda i: ypre[i])
    eta_pre = [(ypre[i] - bed_pre) / (ytop - bed_pre) for i in order]

    _, _, _, ccase = internal_field(os.path.join(case, "0", "C"))
    bed = sorted((c[0], c[1]) for c in patch_values(os.path.join(case, "0", "C"), "bed"))
    bx = [b[0] for b in bed]

    def bed_at(x):
        k = bisect.bisect_left(bx, x)
        if k == 0:
            return bed[0][1]
        if k == len(bed):
            return bed[-1][1]
        w = (x - bx[k - 1]) / (bx[k] - bx[k - 1])
        return (1 - w) * bed[k - 1][1] + w * bed[k][1]

    def interp(values, eta):
        k = bisect.bisect_left(eta_pre, eta)
        if k == 0:
            return values[order[0]]
        if k == len(order):
            return values[order[-1]]
        w = (eta - eta_pre[k - 1]) / (eta_pre[k] - eta_pre[k - 1])
        a, b = values[order[k - 1]], values[order[k]]
        if isinstance(a, tuple):
            return tuple((1 - w) * p + w * q for p, q in zip(a, b))
        return (1 - w) * a + w * b

    etas = []
    for c in ccase:
        yb = bed_at(c[0])
        etas.append((c[1] - yb) / (ytop - yb))
    for name in ("U", "k", "omega", "nut"):
        _, _, _, vpre = internal_field(os.path.join(pre, time, name))
        path = os.path.join(case, "0", name)
        text, start, end, _ = internal_field(path)
        vals = [interp(vpre, e) for e in etas]
        if isinstance(vals[0], tuple):
            vals = [(v[0], 0.0, 0.0) for v in vals]   # along the bed: no vertical flow
            body = "\n".join("(%.10g %.10g %.10g)" % v for v in vals)
            field = f"internalField   nonuniform List<vector> {len(vals)}\n(\n{body}\n);"
        else:
            body = "\n".join("%.10g" % v for v in vals)
            field = f"internalField   nonuniform List<scalar> {len(vals)}\n(\n{body}\n);"
        # boundary entries that copy the internal field ($internalField) keep
        # the case's original uniform value: a patch needs its own size
        original = text[start:end].split(None, 1)[1].rstrip(";").strip()
        rest = text[end:].replace("$internalField", original)
        with open(path, "w") as f:
            f.write(text[:start] + field + rest)
    print(f"precursor.py: {len(ccase)} cells of {case} from {pre}/{time} "
          f"(u at the top {interp(internal_field(os.path.join(pre, time, 'U'))[3], 1.0)[0]:.4g} m/s)")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = p.add_subparsers(dest="mode", required=True)
    m = sub.add_parser("mesh")
    m.add_argument("pre")
    m.add_argument("--depth", type=float, required=True)
    m.add_argument("--ny", type=int, default=30)
    m.add_argument("--dyBed", type=float, required=True)
    m.add_argument("--yFlat", type=float, required=True)
    q = sub.add_parser("map")
    q.add_argument("pre")
    q.add_argument("time")
    q.add_argument("case")
    q.add_argument("--top", type=float, required=True)
    a = p.parse_args()
    if a.mode == "mesh":
        write_mesh(a.pre, a.depth, a.ny, a.dyBed, a.yFlat)
    else:
        map_fields(a.pre, a.time, a.case, a.top)


if __name__ == "__main__":
    main()
