#!/usr/bin/env python3
"""Checks of shieldsCurve (tests/shieldsCurve/Allrun).

    check.py CASE WORK

CASE: the tutorial tutorials/singleGrain/shieldsCurve, run at 6 sizes (s = 2.65,
nu = 1e-6 m^2/s, g = 9.81 m/s^2, rho_f = 1000 kg/m^3, mu = 0.5, knScaled 1e4,
bisection to relativeWidth 0.002). WORK: a scratch folder for the copies this
script runs (a ramp, a frictionless grain, bad input).

The DDA threshold against Ling's analytic rolling limit theta_L (60 degrees).
The penalty contact moves the contact angle: at the threshold grain 3 has left
grain 1 and presses on grain 2 alone with N2, so |x3 - x1| = d and
|x3 - x2| = d - N2/kn, which gives exactly cos a = (1 - eps)/2, eps = N2/(kn d):
a = 60 deg + eps/sqrt(3) to first order, and tan a grows by (4/3) eps relative.
The balance F_l + F_d tan a = W is then met at a lower theta: the drag term is
at most W, and the push F_l + F_d tan a grows with theta at least as theta^0.5
(the weakest law: Stokes drag under the log law, F_d ~ u*), so the DDA's theta
lies below theta_L by at most (4/3 eps)/0.5 = (8/3) eps relative. With
N2 = (W - F_l)/sin a <= W/sin 60 = 1.155 W, eps <= 1.155/knScaled, so
    margin = 3.08/knScaled  (3.1e-4 at knScaled = 1e4).
Checks: theta_lo <= theta_L <= theta_hi (1 + margin); the same laws at the
penalty's angle (theta_ling_penalty, the library's) inside [theta_lo, theta_hi];
|theta/theta_L - 1| <= 0.5 %; the bracket no wider than relativeWidth; mode
rolling (mu = 0.5); the regression values of physics.md; fewer runs than the
paper's ramp to the same resolution; bad input stops before any output.
Prints one PASS/FAIL line per check; exits 1 if any failed."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, copy_case, edit, finish, read_table_header, run_app  # noqa: E402

case, work = sys.argv[1], sys.argv[2]
DAT = os.path.join("postProcessing", "shieldsCurve", "0", "shieldsCurve.dat")
COLUMNS = ("d Re_star theta theta_lo theta_hi theta_ling_rolling theta_ling_lifting "
           "theta_shields cpu_s mode runs").split()
# physics.md, "Drag and lift laws": rolling limit, rounded to 3 decimals
REFERENCE = {0.032: 0.064, 4.7: 0.050, 21.0: 0.028, 119.0: 0.032, 771.0: 0.037}
KN_SCALED = 1e4
MARGIN = (8.0/3.0)*1.1547/KN_SCALED
RELATIVE_WIDTH = 0.002


def bracketChecks(tag, rows, width):
    for r in rows:
        lo, hi, th, tl = r["theta_lo"], r["theta_hi"], r["theta"], r["theta_ling_rolling"]
        where = "%s d %.4g Re* %.4g" % (tag, r["d"], r["Re_star"])
        check("lingInsideBracket", lo <= tl <= hi*(1 + MARGIN),
              "%s: theta_L %.6f in [%.6f, %.6f] (+margin %.1e) %s" % (
                  where, tl, lo, hi, MARGIN, r.get("regime", "")))
        check("penaltyLingInsideBracket", lo <= r["theta_ling_penalty"] <= hi,
              "%s: theta_ling_penalty %.6f in [%.6f, %.6f]" % (
                  where, r["theta_ling_penalty"], lo, hi))
        check("within0.5percent", abs(th/tl - 1) <= 0.005,
              "%s: theta %.6f vs theta_L %.6f (%+.3f %%)" % (where, th, tl, 100*(th/tl - 1)))
        check("bracketWidth", (hi - lo)/th <= width*(1 + 1e-9),
              "%s: (hi - lo)/theta = %.2e <= %.2e, %d runs, %.3f CPU s" % (
                  where, (hi - lo)/th, width, r["runs"], r["cpu_s"]))


# --- the bisection table ------------------------------------------------------------
header, rows, _ = read_table_header(os.path.join(case, DAT))
check("header", header[:len(COLUMNS)] == COLUMNS, " ".join(header[:len(COLUMNS)]))
check("rows", len(rows) == 6, "%d rows" % len(rows))
bracketChecks("bisection", rows, RELATIVE_WIDTH)
for r in rows:
    check("modeRolling", r["mode"] == "rolling",
          "d %.4g: mode %s (mu 0.5)" % (r["d"], r["mode"]))
for ref, theta in sorted(REFERENCE.items()):
    r = min(rows, key=lambda r: abs(r["Re_star"]/ref - 1))
    check("physicsRegression", abs(r["Re_star"]/ref - 1) < 0.01 and abs(r["theta"] - theta) <= 0.0006,
          "Re* %.4g (ref %g): theta %.5f vs %.3f" % (r["Re_star"], ref, r["theta"], theta))
sw = [r for r in rows if r["regime"] == "switch"]
check("regimeSwitchFlagged", len(sw) == 1 and sw[0]["Re_star_lo"] < 30 <= sw[0]["Re_star_hi"],
      "%d row(s) straddle Re* = 30: %s" % (len(sw), ", ".join("d %.4g [%.4f, %.4f]" % (
          r["d"], r["Re_star_lo"], r["Re_star_hi"]) for r in sw)))

# --- the paper's ramp at one size, to the same resolution ---------------------------
ramp = copy_case(case, os.path.join(work, "ramp"))
dictFile = os.path.join(ramp, "system", "shieldsCurveDict")
edit(dictFile, r"^d \(.*\);", "d (9.903e-4);")
edit(dictFile, r"^search .*;", "search ramp;")
edit(dictFile, r"^deltaUStar .*;", "deltaUStar %g;" % (RELATIVE_WIDTH/2))
edit(dictFile, r"^rampStart .*;", "rampStart 0.9;")
rc, out = run_app("shieldsCurve", ramp, 120)
if rc == 0:
    _, rr, _ = read_table_header(os.path.join(ramp, DAT))
    # theta ~ u*^2: a u* step of w/2 of u* gives a bracket of ~w in theta
    bracketChecks("ramp", rr, RELATIVE_WIDTH*1.05)
    b = [r for r in rows if abs(r["d"]/9.903e-4 - 1) < 1e-6][0]
    check("bisectionFewerRuns", b["runs"] < rr[0]["runs"],
          "d 9.903e-4: bisection %d runs (%.3f s) against the ramp's %d (%.3f s) from 0.9 u*_est"
          " (from u* = 0 it would take ~%d)" % (b["runs"], b["cpu_s"], rr[0]["runs"], rr[0]["cpu_s"],
                                              int(1/(RELATIVE_WIDTH/2))))
else:
    check("rampRuns", False, "exit %d\n%s" % (rc, out[-2000:]))

# --- a frictionless grain slides, over the same threshold ----------------------------
slide = copy_case(case, os.path.join(work, "frictionless"))
dictFile = os.path.join(slide, "system", "shieldsCurveDict")
edit(dictFile, r"^d \(.*\);", "d (2.999e-3);")
props = os.path.join(slide, "constant", "ddaProperties")
edit(props, r"^(\s*)kt\s+\S+;", r"\1kt 0;")
edit(props, r"^(\s*)mu\s+\S+;", r"\1mu 0;")
rc, out = run_app("shieldsCurve", slide, 120)
if rc == 0:
    _, rs, _ = read_table_header(os.path.join(slide, DAT))
    check("frictionlessSlides", rs[0]["mode"] == "sliding", "mode %s (mu 0)" % rs[0]["mode"])
    bracketChecks("frictionless", rs, RELATIVE_WIDTH)
else:
    check("frictionlessRuns", False, "exit %d\n%s" % (rc, out[-2000:]))

# --- bad input: a FatalIOError naming the entry and value, and no output -------------
for name, target, pattern, repl, words in [
    ("windowNegative", "system/shieldsCurveDict", r"^window .*;", "window -1;", ["window", "-1"]),
    ("sizesReversed", "system/shieldsCurveDict", r"^d \(.*\);", "dMin 1e-2; dMax 1e-4; nD 5;",
     ["dMin", "dMax", "0.0001"]),
    ("knTooSoft", "system/shieldsCurveDict", r"^knScaled .*;", "knScaled 10;",
     ["maxStaticOverlap", "knScaled"]),
]:
    bad = copy_case(case, os.path.join(work, name))
    edit(os.path.join(bad, target), pattern, repl)
    rc, out = run_app("shieldsCurve", bad, 120)
    found = [w for w in words if w not in out]
    check("badInput_" + name, rc != 0 and not found and not os.path.exists(os.path.join(bad, "postProcessing")),
          "exit %d, message names %s%s, postProcessing %s" % (
              rc, words, "" if not found else " (missing %s)" % found,
              "absent" if not os.path.exists(os.path.join(bad, "postProcessing")) else "WRITTEN"))

finish()
