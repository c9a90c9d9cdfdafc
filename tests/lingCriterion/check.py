#!/usr/bin/env python3
"""Checks of lingCriterion (tests/lingCriterion/Allrun).

    check.py CASE WORK

CASE: the tutorial tutorials/singleGrain/lingCriterion, already run (s = 2.65,
nu = 1e-6 m^2/s, g = 9.81 m/s^2, rho_f = 1000 kg/m^3, 40 log-spaced sizes).
WORK: a scratch folder for the copies this script runs: one at the grain sizes
of the regression values, and several with bad input.

Reference values (physics.md, "Drag and lift laws"): the rolling limit gives,
rounded to 3 decimals, theta_cr = 0.064 at Re* = 0.032, 0.060 at 0.99,
0.050 at 4.7, 0.028 at 21, 0.032 at 119, 0.037 at 771.
Prints one PASS/FAIL line per check; exits 1 if any failed."""
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "common"))
from ddatest import check, copy_case, edit, finish, read_table_header, run_app  # noqa: E402
sys.path.insert(0, os.path.join(os.environ["DDAFOAM_PROJECT_DIR"], "tutorials", "common"))
import shields  # noqa: E402

case, work = sys.argv[1], sys.argv[2]
s, nu, g, rhoF = 2.65, 1e-6, 9.81, 1000.0
DAT = os.path.join("postProcessing", "lingCriterion", "0", "lingCriterion.dat")
COLUMNS = ("d s Re_star_rolling theta_rolling uStar_rolling Re_star_lifting theta_lifting "
           "uStar_lifting theta_paphitis theta_soulsby_whitehouse theta_brownlie "
           "regime_rolling").split()
REFERENCE = [(0.032, 0.064), (0.99, 0.060), (4.7, 0.050), (21.0, 0.028), (119.0, 0.032),
             (771.0, 0.037)]
TOLERANCE = 0.001   # on theta: the reference is rounded to 0.0005, plus interpolation


def rel(a, b):
    return abs(a - b) / abs(b)


# Formulas recomputed here (physics.md, Experimental Shields curve: the plots' own,
# tutorials/common/shields.py; Drag and lift laws)
paphitis, soulsbyWhitehouse, brownlie = shields.paphitis, shields.soulsby_whitehouse, shields.brownlie


def laminarRolling(R):
    # paper eq. 3 as corrected in physics.md: (pi/6)/((3/2) pi tan 60 + Re*/2)
    return (math.pi / 6) / (1.5 * math.pi * math.sqrt(3) + R / 2)


def grainReynolds(d):
    return math.sqrt((s - 1) * g * d) * d / nu


def dimensionlessGrainSize(d):
    return d * ((s - 1) * g / nu ** 2) ** (1 / 3)


def checkTable(tag, rows):
    """Checks that hold on every row of any table of this set-up."""
    bad = [r["d"] for r in rows if not r["theta_lifting"] > r["theta_rolling"]]
    check(tag + "LiftingAboveRolling", not bad,
          "%d rows, theta_lifting > theta_rolling on all" % len(rows) if not bad
          else "not at d = %s" % bad[:5])

    errs = [rel(r["theta_paphitis"], paphitis(r["Re_star_paphitis"])) for r in rows]
    check(tag + "PaphitisFormula", max(errs) < 1e-6,
          "theta_paphitis vs formula at Re_star_paphitis: max rel %.1e" % max(errs))
    # The fit's Re* is the parametric one: Re* = Re_p sqrt(theta) at this d.
    errs = [rel(r["Re_star_paphitis"], grainReynolds(r["d"]) * math.sqrt(r["theta_paphitis"]))
            for r in rows]
    check(tag + "PaphitisOnReStarAxes", max(errs) < 1e-6,
          "Re_star_paphitis vs Re_p sqrt(theta): max rel %.1e" % max(errs))
    errs = [rel(r["theta_soulsby_whitehouse"], soulsbyWhitehouse(dimensionlessGrainSize(r["d"])))
            for r in rows]
    check(tag + "SoulsbyWhitehouseFormula", max(errs) < 1e-6,
          "theta vs formula at D* of d: max rel %.1e" % max(errs))
    errs = [rel(r["theta_brownlie"], brownlie(grainReynolds(r["d"]))) for r in rows]
    check(tag + "BrownlieFormula", max(errs) < 1e-6,
          "theta vs formula at Re_p of d: max rel %.1e" % max(errs))

    # Rolling limit: laminar rows on the closed form, Shields parameter consistent
    lam = [r for r in rows if r["regime_rolling"] == "laminar"]
    errs = [rel(r["theta_rolling"], laminarRolling(r["Re_star_rolling"])) for r in lam]
    check(tag + "LaminarRollingClosedForm", bool(lam) and max(errs) < 1e-8,
          "%d laminar rows vs (pi/6)/((3/2) pi sqrt3 + Re*/2): max rel %.1e"
          % (len(lam), max(errs) if errs else float("nan")))
    errs = []
    for r in rows:
        for lim in ("rolling", "lifting"):
            u = r["uStar_" + lim]
            errs.append(rel(r["theta_" + lim], u * u / ((s - 1) * g * r["d"])))
            errs.append(rel(r["Re_star_" + lim], u * r["d"] / nu))
    check(tag + "ShieldsAndReynoldsOfUStar", max(errs) < 1e-9,
          "theta = u*^2/((s-1) g d), Re* = u* d/nu: max rel %.1e" % max(errs))


# --- 1. the tutorial's table
datFile = os.path.join(case, DAT)
if not os.path.isfile(datFile):
    check("tutorialTable", False, "no " + DAT)
    sys.exit(1)
header, rows, nHeaders = read_table_header(datFile)
check("tutorialTable", header[:len(COLUMNS)] == COLUMNS and nHeaders == 1 and len(rows) == 40
      and all(len(r) == len(header) for r in rows),
      "%d rows, %d columns, header %s" % (len(rows), len(header), " ".join(header[:3]) + " ..."))
ReRoll = [r["Re_star_rolling"] for r in rows]
check("tutorialReStarRange", 0.02 < min(ReRoll) < 0.04 and 3000 < max(ReRoll) < 7000,
      "rolling Re* from %.3g to %.4g" % (min(ReRoll), max(ReRoll)))
# lingSwitch at laminarLimit 30: laminar below, turbulent above, and the
# sizes whose grain holds under the laminar law and moves under the
# turbulent one at exactly Re* = 30 ('switch').
def expectedRegime(r):
    R = r["Re_star_rolling"]
    return "switch" if abs(R - 30) < 1e-9 * 30 else ("laminar" if R < 30 else "turbulent")


wrong = [(r["Re_star_rolling"], r["regime_rolling"]) for r in rows
         if r["regime_rolling"] != expectedRegime(r)]
nSwitch = [r["regime_rolling"] for r in rows].count("switch")
check("tutorialRegimes", not wrong and nSwitch >= 1,
      "laminar below Re* = 30, turbulent above, %d 'switch' rows at 30" % nSwitch if not wrong
      else "wrong regime at (Re*, regime) %s" % wrong[:4])
checkTable("tutorial", rows)

# Regression values read off the tutorial's table: log-log interpolation in
# Re* between the two rows around each Re*, both on the same branch.
branch = [r for r in rows if r["regime_rolling"] != "switch"]
for R, ref in REFERENCE:
    pair = [(a, b) for a, b in zip(branch, branch[1:])
            if a["Re_star_rolling"] <= R <= b["Re_star_rolling"]
            and a["regime_rolling"] == b["regime_rolling"]]
    if not pair:
        check("tutorialRegression_Re%g" % R, False, "no two rows of one branch around Re* = %g" % R)
        continue
    a, b = pair[0]
    w = math.log(R / a["Re_star_rolling"]) / math.log(b["Re_star_rolling"] / a["Re_star_rolling"])
    theta = math.exp((1 - w) * math.log(a["theta_rolling"]) + w * math.log(b["theta_rolling"]))
    check("tutorialRegression_Re%g" % R, abs(theta - ref) <= TOLERANCE,
          "theta_rolling %.5f (interpolated) vs %.3f +- %g" % (theta, ref, TOLERANCE))

# --- 2. the same case at the regression values' own sizes: d from
# Re*^2 = theta (s-1) g d^3/nu^2 with the reference theta, so each row's Re*
# is the reference Re* to within the rounding of theta (< 1%).
regression = copy_case(case, os.path.join(work, "regression"))
sizes = [(R * R * nu * nu / (ref * (s - 1) * g)) ** (1 / 3) for R, ref in REFERENCE]
edit(os.path.join(regression, "system", "lingCriterionDict"),
     r"^dMin[^\n]*\ndMax[^\n]*\nnD[^\n]*$",
     "d               (%s);" % " ".join("%.9g" % d for d in sizes))
rc, out = run_app("lingCriterion", regression, 60)
regDat = os.path.join(regression, DAT)
if rc != 0 or not os.path.isfile(regDat):
    check("regressionRun", False, "exit %d: %s" % (rc, out.strip().splitlines()[-3:]))
else:
    _, regRows, _ = read_table_header(regDat)
    check("regressionRun", len(regRows) == len(REFERENCE), "%d rows (d list)" % len(regRows))
    for (R, ref), r in zip(REFERENCE, regRows):
        ok = rel(r["Re_star_rolling"], R) < 0.02 and abs(r["theta_rolling"] - ref) <= TOLERANCE
        check("regression_Re%g" % R, ok,
              "Re* %.4g, theta_rolling %.5f vs %.3f +- %g (%s)"
              % (r["Re_star_rolling"], r["theta_rolling"], ref, TOLERANCE, r["regime_rolling"]))
    checkTable("regression", regRows)

# --- 3. bad input: must fail, say which entry and value, and write nothing
badCases = [
    ("badInput_nuNegative", "constant/ddaProperties", r"^(\s*)nu\s+[^;]*;", r"\1nu -1;",
     [r"\bnu\b", r"-1\b"]),
    ("badInput_velocityModel", "constant/ddaProperties", r"^(\s*)velocityModel\s+\w+;",
     r"\1velocityModel linq;", ["velocityModel", "linq", "ling", "spalding"]),
    ("badInput_particleShape", "constant/ddaProperties", r"^particleShape\s+\w+;",
     "particleShape cube;", ["particleShape", "cube", "sphere", "cylinder"]),
    ("badInput_gravityZero", "constant/ddaProperties", r"^gravity\s+\([^)]*\);",
     "gravity (0 0);", ["gravity", r"\(0 0\)"]),
    ("badInput_grainDensity", "constant/ddaProperties", r"^(\s*)rho\s+2650;", r"\1rho 0;",
     [r"\brho\b", r"\b0\b"]),
    ("badInput_dMinAboveDMax", "system/lingCriterionDict", r"^dMax\s+[^;]*;", "dMax 1e-6;",
     ["dMin", "dMax", "1e-06"]),
]
for name, rel_path, pattern, repl, expect in badCases:
    bad = copy_case(case, os.path.join(work, name))
    edit(os.path.join(bad, rel_path), pattern, repl)
    rc, out = run_app("lingCriterion", bad, 60)
    missing = [e for e in expect if not re.search(e, out)]
    written = os.path.exists(os.path.join(bad, "postProcessing", "lingCriterion"))
    fatal = "FOAM FATAL IO ERROR" in out and os.path.basename(rel_path) in out
    check(name, rc != 0 and not missing and not written and fatal,
          "exit %d, FatalIOError naming the file %s, message names %s%s%s"
          % (rc, "yes" if fatal else "NO", expect,
             "" if not missing else " (MISSING %s)" % missing,
             ", postProcessing/lingCriterion WRITTEN" if written else ", nothing written"))

# --- 4. the plot, when matplotlib is there
png = os.path.join(case, "postProcessing", "lingCriterion", "0", "lingCriterion.png")
try:
    import matplotlib  # noqa: F401
    check("shieldsPlot", os.path.isfile(png) and os.path.getsize(png) > 20000,
          "%s, %d bytes" % (os.path.basename(png), os.path.getsize(png) if os.path.isfile(png) else 0))
except ImportError:
    print("SKIP shieldsPlot: no matplotlib for " + sys.executable)

finish()
