#!/usr/bin/env python3
"""Checks of tests/landform/Allrun. Prints PASS/FAIL lines; exit 1 on a failure.

    check.py generator CASE ALPHA_DEG NBASE   the heap createLandform wrote
    check.py rest CASE                        ddaSolver's last state against it
    check.py threshold DAT1 DAT2              two landformShields runs
"""
import csv
import glob
import math
import os
import re
import sys

import numpy as np

ROW = math.sqrt(3.0)/2.0


def read_discs(path):
    with open(path) as f:
        rows = list(csv.DictReader(l for l in f if not l.startswith("#")))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def predicted_count(n_base, alpha):
    """Lattice points of the centres' triangle, by brute force (Landform.hpp)."""
    w0 = 0.5*(n_base - 1)
    count = 0
    for r in range(100000):
        w = w0 - r*ROW/math.tan(alpha)
        if w < -1e-9:
            break
        for j in range(-2*n_base, 2*n_base + 1):
            if abs(j - w0 + 0.5*r) <= w + 1e-9:
                count += 1
    return count


def face_fit(x, y, d, side):
    """atan|slope| of the outermost centre of each row (apex row left out), and
    the centres used."""
    rows = np.rint((y - 0.5*d)/(ROW*d)).astype(int)
    pts = []
    for r in sorted(set(rows))[:-1]:
        m = rows == r
        k = np.argmax(side*x[m])
        pts.append((x[m][k], y[m][k]))
    pts = np.array(pts)
    slope = np.polyfit(pts[:, 0], pts[:, 1], 1)[0]
    return math.atan(abs(slope)), pts


def generator(case, alpha_deg, n_base):
    alpha = math.radians(alpha_deg)
    disc = read_discs(os.path.join(case, "constant", "discs.csv"))
    x, y, d = disc["x"], disc["y"], disc["d"][0]
    ok = True
    fails = []
    n = len(x)
    expected = predicted_count(n_base, alpha)
    log = open(os.path.join(case, "log.createLandform")).read()
    m = re.search(r"(\d+) discs in (\d+) rows", log)
    if n != expected or not m or int(m.group(1)) != expected:
        fails.append("count %d (log %s), predicted %d" % (n, m.group(1) if m else "?", expected))
    # overlaps: settled static overlaps only (kn d/W ~ 1e4: ~1e-4 d per row above)
    dx = x[:, None] - x[None, :]
    dy = y[:, None] - y[None, :]
    gap = np.sqrt(dx*dx + dy*dy) - d
    np.fill_diagonal(gap, np.inf)
    overlap = max(0.0, -gap.min()/d)
    if overlap > 1e-2:
        fails.append("largest overlap %.3g d > 0.01 d" % overlap)
    # faces: fitted angle within one grain over the face length, centres within d of the line
    half_width = 0.5*(n_base - 1)*d
    face = half_width/math.cos(alpha)
    angles = []
    for side in (-1, 1):
        a, pts = face_fit(x, y, d, side)
        angles.append(math.degrees(a))
        if abs(a - alpha) > math.atan(d/face):
            fails.append("face %+d at %.3f deg, alpha %.3f +- %.3f" % (
                side, math.degrees(a), alpha_deg, math.degrees(math.atan(d/face))))
        x0 = side*half_width
        dist = np.abs((pts[:, 0] - x0)*math.sin(alpha) + side*(pts[:, 1] - 0.5*d)*math.cos(alpha))
        if dist.max() > d:
            fails.append("face %+d: a centre %.3g d from the side line" % (side, dist.max()/d))
    # symmetry of the settled heap: each centre has a mirror image within 1e-3 d
    mirror = np.sqrt((x[:, None] + x[None, :])**2 + (y[:, None] - y[None, :])**2).min(axis=1)
    asym = mirror.max()/d
    if asym > 1e-3:
        fails.append("mirror images up to %.3g d apart" % asym)
    # every base disc fixed (fixedBase yes), none above
    base = np.rint((y - 0.5*d)/(ROW*d)) == 0
    if not (disc["fixed"][base] == 1).all() or (disc["fixed"][~base] == 1).any():
        fails.append("fixed flags not on the base row only")
    if fails:
        print("FAIL landformGenerator: " + "; ".join(fails))
        return False
    print("PASS landformGenerator: %d discs (predicted %d), largest overlap %.2g d,"
          " faces %.3f/%.3f deg (alpha %g, tolerance %.3f), asymmetry %.1g d"
          % (n, expected, overlap, angles[0], angles[1], alpha_deg,
             math.degrees(math.atan(d/face)), asym))
    return ok


def rest(case):
    start = read_discs(os.path.join(case, "constant", "discs.csv"))
    times = sorted((float(os.path.basename(p)), p) for p in glob.glob(os.path.join(case, "[0-9]*"))
                   if os.path.isfile(os.path.join(p, "discs.csv")) and float(os.path.basename(p)) > 0)
    t, last = times[-1]
    end = read_discs(os.path.join(last, "discs.csv"))
    d = start["d"][0]
    disp = np.hypot(end["x"] - start["x"], end["y"] - start["y"]).max()/d
    speed = np.hypot(end["vx"], end["vy"]).max()
    tg = math.sqrt(d/(9.81*1.65/2.65))
    log = open(os.path.join(case, "log.createLandform")).read()
    m = re.search(r"largest displacement ([0-9.eE+-]+) d", log)
    # at rest: the static overlaps move centres by ~1e-4 d; a grain that leaves moves ~0.5 d.
    # discs.csv carries no contact history: ddaSolver starts with unloaded tangential springs,
    # whose release sets the contacts vibrating (normalDamping 0) at speeds ~1e-3 sqrt(g d),
    # far below a grain that rolls (~ d/t_g ~ 0.8 sqrt(g d)).
    if disp < 1e-3 and speed < 1e-2*math.sqrt(9.81*d):
        print("PASS landformRest: ddaSolver, no flow, %.3g s = %.2f t_g: largest displacement"
              " %.2g d, largest speed %.2g m/s (createLandform's rest window: %s d)"
              % (t, t/tg, disp, speed, m.group(1) if m else "?"))
        return True
    print("FAIL landformRest: largest displacement %.3g d (limit 1e-3), speed %.3g m/s (limit %.3g)"
          % (disp, speed, 1e-2*math.sqrt(9.81*d)))
    return False


def read_dat(path):
    with open(path) as f:
        lines = f.read().splitlines()
    header = lines[0].lstrip("#").split()
    rows = [l.split() for l in lines if l and not l.startswith("#")]
    return [dict(zip(header, r)) for r in rows]


def threshold(dat1, dat2):
    a, b = read_dat(dat1), read_dat(dat2)
    fails = []
    if len(a) != 1 or len(b) != 1:
        print("FAIL landformThreshold: expected one row each, got %d, %d" % (len(a), len(b)))
        return False
    a, b = a[0], b[0]
    for k in ("theta_lo", "theta_hi", "uStar_lo", "uStar_hi", "runs", "left"):
        if a[k] != b[k]:
            fails.append("%s differs: %s against %s" % (k, a[k], b[k]))
    lo, hi, th = float(a["theta_lo"]), float(a["theta_hi"]), float(a["theta"])
    if not (0 < lo < hi) or (hi - lo)/th > 0.05*(1 + 1e-9):
        fails.append("bracket [%g, %g] not narrow (relativeWidth 0.05)" % (lo, hi))
    if int(a["left"]) < 1 or float(a["rest_displacement"]) > 1e-3:
        fails.append("no grain left at theta_hi, or the heap was not at rest")
    if fails:
        print("FAIL landformThreshold: " + "; ".join(fails))
        return False
    flat = float(a["theta_flat_at_Re"])
    print("PASS landformThreshold: alpha %s deg, d %s m, Re* %.3g: theta %.4f [%.4f, %.4f],"
          " identical in both runs (%s runs); flat-bed rolling (Ling) at that Re* %.4f:"
          " landform %s it (ratio %.2f; reported, not asserted)"
          % (a["alpha"], a["d"], float(a["Re_star"]), th, lo, hi, a["runs"], flat,
             "above" if lo > flat else ("below" if hi < flat else "on"), th/flat))
    return True


def same(uniform, wall):
    """The wall-shear source with the same shear on every face is the uniform u*."""
    a, b = read_dat(uniform), read_dat(wall)
    if len(a) != 1 or len(b) != 1:
        print("FAIL landformWallShear: expected one row each, got %d, %d" % (len(a), len(b)))
        return False
    a, b = a[0], b[0]
    keys = ("theta_lo", "theta_hi", "runs", "left", "first_x", "qStar")
    diff = ["%s: %s against %s" % (k, a[k], b[k]) for k in keys if a[k] != b[k]]
    if diff or float(b["theta_max"]) != float(b["theta"]):
        print("FAIL landformWallShear: uniform table differs from the uniform profile: "
              + "; ".join(diff) + " (theta_max %s, theta %s)" % (b["theta_max"], b["theta"]))
        return False
    print("PASS landformWallShear: a bedShear.csv of uniform shear gives the uniform profile's"
          " bracket [%s, %s] exactly (%s runs, %s grains left)"
          % (a["theta_lo"], a["theta_hi"], a["runs"], a["left"]))
    return True


def main():
    mode = sys.argv[1]
    if mode == "generator":
        ok = generator(sys.argv[2], float(sys.argv[3]), int(sys.argv[4]))
    elif mode == "rest":
        ok = rest(sys.argv[2])
    elif mode == "threshold":
        ok = threshold(sys.argv[2], sys.argv[3])
    elif mode == "same":
        ok = same(sys.argv[2], sys.argv[3])
    else:
        raise SystemExit("unknown mode " + mode)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
