#!/usr/bin/env python3
"""Checks of the models of one's own (tests/userModels/Allrun).

    check.py ling CASE              lingCriterion under velocityModel constantCoefficients
    check.py misspelt CASE STATUS   the same with a misspelt type: refused
    check.py shear UNIFORM DOUBLED  landformShields under profile uniform and doubled

constantCoefficients (userModels/userModels.C): F_d = 2 tau d^2, F_l = 0.5 tau d^2 with
tau = rho_f u*^2, so the grain on two grains at 60 degrees (physics.md, "Single grain on a
bed") rolls at (pi/6)/(C_L + C_D tan 60) and lifts at (pi/6)/C_L, at every d.
doubled: u* = 2 u*_0 everywhere (leeFactor on the lee face): every run at u*_0 is the uniform
profile's run at 2 u*_0, so the threshold u*_0 halves and theta quarters: the bracket of the
doubled profile, times 4, overlaps the uniform one. Both runs use velocityModel spalding, whose
forces grow with u* (the paper's switch makes them jump at Re* = 30, and the onset of motion is
then not monotone in u*: a bisection may find either side of the jump).
Prints one PASS/FAIL line per check; exits 1 if any failed."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, finish, read_table  # noqa: E402

CD, CL = 2.0, 0.5


def ling(case):
    rows = read_table(os.path.join(case, "postProcessing", "lingCriterion", "0",
                                   "lingCriterion.dat"))
    rolling = (math.pi / 6) / (CL + CD * math.tan(math.pi / 3))
    lifting = (math.pi / 6) / CL
    err_r = max(abs(r["theta_rolling"] / rolling - 1) for r in rows)
    err_l = max(abs(r["theta_lifting"] / lifting - 1) for r in rows)
    check("userLawRolling", err_r < 1e-9,
          f"{len(rows)} sizes: theta_rolling vs (pi/6)/(C_L + C_D sqrt3) = {rolling:.6g}:"
          f" max rel {err_r:.1e}")
    check("userLawLifting", err_l < 1e-9,
          f"{len(rows)} sizes: theta_lifting vs (pi/6)/C_L = {lifting:.6g}: max rel {err_l:.1e}")
    with open(os.path.join(case, "log.lingCriterion")) as f:
        log = f.read()
    check("userLawNamed", "velocityModel constantCoefficients" in log,
          "the summary names the law in use")


def misspelt(case, status):
    with open(os.path.join(case, "log.lingCriterion")) as f:
        log = f.read()
    listed = all(w in log for w in ("constantCoefficient", "constantCoefficients", "ling",
                                    "spalding", "velocityModel"))
    written = os.path.exists(os.path.join(case, "postProcessing"))
    check("userLawMisspelt", status != "0" and "FOAM FATAL IO ERROR" in log and listed
          and not written,
          f"exit {status}; the valid types listed with the library's: {listed};"
          f" nothing written: {not written}")


def shear(uniform, doubled):
    def table(case):
        return read_table(os.path.join(case, "postProcessing", "landformShields", "0",
                                       "landformShields.dat"))
    for u, v in zip(table(uniform), table(doubled)):
        lo, hi = 4 * v["theta_lo"], 4 * v["theta_hi"]
        check("doubledShearHalvesUStar", lo <= u["theta_hi"] and hi >= u["theta_lo"],
              f"d {u['d']:g} m: doubled 4 x [{v['theta_lo']:.5f}, {v['theta_hi']:.5f}] ="
              f" [{lo:.5f}, {hi:.5f}] overlaps uniform [{u['theta_lo']:.5f},"
              f" {u['theta_hi']:.5f}]")
        check("doubledShearThetaMax", abs(v["theta_max"] / (4 * v["theta"]) - 1) < 1e-5,
              f"d {u['d']:g} m: theta_max {v['theta_max']:.6g} vs 4 theta"
              f" {4 * v['theta']:.6g} (uniform: theta_max/theta"
              f" {u['theta_max'] / u['theta']:.4g})")


if __name__ == "__main__":
    {"ling": ling, "misspelt": misspelt, "shear": shear}[sys.argv[1]](*sys.argv[2:])
    finish()
