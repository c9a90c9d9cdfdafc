#!/usr/bin/env -S sh -c 'exec "${DDAFOAM_PYTHON:-/usr/bin/python3}" "$0" "$@"'
# Runs under $DDAFOAM_PYTHON (etc/bashrc), not whichever python3 comes first on PATH.
"""The threshold of motion of triangular bedforms from the two-way coupled
solver (paper 7.2, Fig. 6): for every (alpha, d) of system/coupledThresholdDict,

  1. precursor/  the developed flow over the flat bed, one column of cells
                 (../coupledShear/precursor.py), pisoFoam to equilibrium, then
                 again at the Ubar that gives the spin-up's Shields number;
  2. heap/       the heap (createLandform), the channel over it
                 (../../channel/dune/landformChannel.py), the precursor's
                 profiles mapped onto it, the flow spun up with every grain
                 held fixed (ddaPisoFoam, couple on: <t_s>/bedShear.csv);
  3. oneWay/     landformShields with that bed shear (profile wallShear): the
                 one-way threshold of the same heap, theta_oneWay;
  4. ramp<k>/    the two-way coupled run from the spin-up (grains free, moveBed
                 yes): the mean velocity grows in time (rampedMeanVelocityForce)
                 until the grains crossing the flux gates within a window T
                 reach the threshold count; or, with search bisection,
                 bisection<k>/ runs at fixed Ubar.

Output: CASE/postProcessing/coupledThreshold/0/coupledThreshold.dat (one row
per point, '#' header naming the columns), snapshots/alpha<A>_d<D>.csv (the
grains at the onset). The criterion, the bracket and the columns are in
docs/landform.md, "Two-way coupled threshold".

Usage:
    coupledThreshold.py [CASE]
The dictionary is checked first (checkCoupledThreshold): a bad entry stops the
run before anything is written.
"""
import concurrent.futures
import csv
import json
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import time

PROJECT = os.environ.get("DDAFOAM_PROJECT_DIR", "")
DUNE = os.path.join(PROJECT, "tutorials", "channel", "dune")
PRECURSOR = os.path.join(PROJECT, "tutorials", "landform", "coupledShear", "precursor.py")
CHANNEL = os.path.join(DUNE, "landformChannel.py")
PY = os.environ.get("DDAFOAM_PYTHON", sys.executable)

COLUMNS = ("alpha d Re_star theta theta_lo theta_hi theta_oneWay theta_flat theta_paphitis "
           "theta_oneWay_lo theta_oneWay_hi Re_star_oneWay theta_oneWay_spinUp theta_spinUp "
           "theta_disp theta_crest uStar0 Ubar "
           "t_onset width N_c crossings moved first_x first_zeta first_upstream first_upwards "
           "first_rolling first_lifted top_moved top_lifted low_moved low_rolling frac_upwards "
           "runs fluid_steps cells discs cpu_search_s cpu_s").split()


class PointError(Exception):
    """A point that cannot be completed, with the reason."""


# ------------------------------------------------------------------ helpers

class Runner:
    """Runs the commands of one point, in its folders, and sums their CPU."""

    def __init__(self, log):
        self.log = log
        self.cpu = 0.0

    def say(self, text):
        with open(self.log, "a") as f:
            f.write(text + "\n")

    def run(self, args, cwd, logname, monitor=None):
        """Runs args in cwd into cwd/log.<logname>; monitor(proc) is polled
        every 0.5 s and returns True to stop the process (SIGTERM). Returns
        the CPU seconds of the process (user + system)."""
        with open(os.path.join(cwd, "log." + logname), "w") as out:
            p = subprocess.Popen(args, cwd=cwd, stdout=out, stderr=subprocess.STDOUT)
            stopped = False
            while True:
                pid, status, usage = os.wait4(p.pid, os.WNOHANG)
                if pid:
                    break
                if monitor is not None and not stopped and monitor():
                    p.send_signal(signal.SIGTERM)
                    stopped = True
                time.sleep(0.5)
        cpu = usage.ru_utime + usage.ru_stime
        self.cpu += cpu
        rc = os.waitstatus_to_exitcode(status) if hasattr(os, "waitstatus_to_exitcode") else status
        if rc != 0 and not stopped:
            raise PointError("%s failed in %s (see %s)" % (" ".join(args), cwd,
                                                          os.path.join(cwd, "log." + logname)))
        self.say("%-60s %8.1f s CPU" % (os.path.basename(cwd) + ": " + " ".join(args)[:50], cpu))
        return cpu


def sub(path, pattern, repl, count=1):
    """Replaces pattern (a regex, multiline) in the file path; it must match."""
    text = open(path).read()
    new, n = re.subn(pattern, repl, text, count=count, flags=re.M)
    if n == 0:
        raise PointError("%s: no match for %r" % (path, pattern))
    open(path, "w").write(new)


def times_of(case):
    out = []
    for name in os.listdir(case):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.isdir(os.path.join(case, name)):
            out.append((t, name))
    return sorted(out)


def g(x):
    return "%.10g" % x


def control_dict(case, app, end, dt, write, functions=""):
    open(os.path.join(case, "system", "controlDict"), "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
        "// written by coupledThreshold.py\n"
        "application %s;\nstartFrom latestTime;\nstartTime 0;\nstopAt endTime;\n"
        "endTime %s;\ndeltaT %s;\nwriteControl runTime;\nwriteInterval %s;\npurgeWrite 0;\n"
        "writeFormat ascii;\nwritePrecision 12;\nwriteCompression off;\ntimeFormat general;\n"
        "timePrecision 12;\nrunTimeModifiable false;\nfunctions\n{\n%s}\n"
        % (app, g(end), g(dt), g(write), functions))


def fv_options(case, ubar, scale=None):
    if scale is None:
        body = ("type meanVelocityForce; active yes;\n"
                "    meanVelocityForceCoeffs { selectionMode all; fields (U); Ubar (%s 0 0); }"
                % g(ubar))
    else:
        table = " ".join("(%s %s)" % (g(t), g(f)) for t, f in scale)
        body = ("type rampedMeanVelocityForce; libs (\"libddaFvOptions.so\"); active yes;\n"
                "    rampedMeanVelocityForceCoeffs\n    {\n        selectionMode all; fields (U);"
                " Ubar (%s 0 0);\n        scale table (%s);\n    }" % (g(ubar), table))
    open(os.path.join(case, "system", "fvOptions"), "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object fvOptions; }\n"
        "// written by coupledThreshold.py\nmomentumSource\n{\n    %s\n}\n" % body)


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def read_table(path):
    """A '#'-headed whitespace table: list of dicts of floats (words kept)."""
    names, rows = None, []
    for line in open(path):
        if line.startswith("#"):
            if names is None:
                names = line[1:].split()
            continue
        if line.strip():
            vals = []
            for v in line.split():
                try:
                    vals.append(float(v))
                except ValueError:
                    vals.append(v)
            rows.append(dict(zip(names, vals)))
    return rows


def interp_loglog(x, xs, ys):
    """y(x) on the curve (xs, ys), linear in log-log; xs increasing."""
    if x <= xs[0]:
        i = 0
    elif x >= xs[-1]:
        i = len(xs) - 2
    else:
        i = max(k for k in range(len(xs) - 1) if xs[k] <= x)
    lx0, lx1 = math.log(xs[i]), math.log(xs[i + 1])
    if lx1 == lx0:
        return ys[i]
    w = (math.log(x) - lx0) / (lx1 - lx0)
    return math.exp((1 - w) * math.log(ys[i]) + w * math.log(ys[i + 1]))


# ------------------------------------------------------------------ settings

def check_settings(case):
    """checkCoupledThreshold's JSON; exits (nothing written) on a bad entry."""
    p = subprocess.run(["checkCoupledThreshold", "-case", case], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    if p.returncode != 0:
        sys.stderr.write(p.stdout)
        sys.exit("coupledThreshold.py: system/coupledThresholdDict refused (above); nothing written")
    for line in p.stdout.splitlines():
        if line.startswith("coupledThresholdSettings "):
            return json.loads(line.split(" ", 1)[1])
    sys.exit("coupledThreshold.py: no settings line from checkCoupledThreshold")


class Physics:
    def __init__(self, cfg, d):
        self.d = d
        self.s = cfg["rhoS"] / cfg["rhoF"]
        self.gmag = cfg["g"]
        self.nu = cfg["nu"]
        self.gp = (self.s - 1) / self.s * self.gmag          # g' = (s-1)/s g
        self.tg = math.sqrt(d / self.gp)                      # t_g = sqrt(d/g')
        self.T = cfg["criterion"]["window"] * self.tg
        vol = math.pi * d ** 3 / 6 if cfg["shape"] == "sphere" else math.pi * d ** 2 / 4
        self.W = (cfg["rhoS"] - cfg["rhoF"]) * self.gmag * vol
        self.kn = cfg["knScaled"] * self.W / d

    def theta(self, ustar):
        return ustar ** 2 / ((self.s - 1) * self.gmag * self.d)

    def ustar(self, theta):
        return math.sqrt(theta * (self.s - 1) * self.gmag * self.d)

    def Re(self, theta):
        return self.ustar(theta) * self.d / self.nu


# ------------------------------------------------------------------ flat bed

def flat_bed(case, cfg, runner):
    """Ling's flat-bed rolling threshold and the Paphitis fit (lingCriterion):
    {d: theta_rolling} at the study's sizes and the curves against Re*."""
    work = os.path.join(case, "points", "flat")
    os.makedirs(os.path.join(work, "system"), exist_ok=True)
    os.makedirs(os.path.join(work, "constant"), exist_ok=True)
    shutil.copy(os.path.join(case, "constant", "ddaProperties"), os.path.join(work, "constant"))
    shutil.copy(os.path.join(case, "system", "controlDict"), os.path.join(work, "system"))
    dense = [10 ** (-5 + 3.7 * k / 59) for k in range(60)]
    sizes = sorted(set(dense) | set(cfg["d"]))
    open(os.path.join(work, "system", "lingCriterionDict"), "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object lingCriterionDict; }\n"
        "d (%s);\n" % " ".join(repr(x) for x in sizes))
    runner.run(["lingCriterion"], work, "lingCriterion")
    rows = read_table(os.path.join(work, "postProcessing", "lingCriterion", "0", "lingCriterion.dat"))
    at_d = {r["d"]: r["theta_rolling"] for r in rows}
    ling = sorted((r["Re_star_rolling"], r["theta_rolling"]) for r in rows)
    paph = sorted((r["Re_star_paphitis"], r["theta_paphitis"]) for r in rows)
    return at_d, ling, paph


# ------------------------------------------------------------------ one point

def fresh_case(path, cfg, ph, tutorial):
    """A copy of the dune case's fluid set-up with this point's ddaProperties."""
    if os.path.exists(path):
        shutil.rmtree(path)
    os.makedirs(path)
    for part in ("0.orig", "constant", "system"):
        shutil.copytree(os.path.join(DUNE, part), os.path.join(path, part))
    shutil.copy(os.path.join(tutorial, "constant", "ddaProperties"), os.path.join(path, "constant"))
    dp = os.path.join(path, "constant", "ddaProperties")
    sub(dp, r"^(\s*kn\s+)[^;]*;", r"\g<1>%s;" % g(ph.kn))
    sub(dp, r"^(\s*kt\s+)[^;]*;", r"\g<1>%s;" % g(ph.kn))
    sub(dp, r"^(\s*smoothingWidth\s+)[^;]*;", r"\g<1>%s;" % g(cfg["flow"]["bedSmoothing"] * ph.d))
    for f in ("decomposeParDict",):
        p = os.path.join(path, "system", f)
        if os.path.exists(p):
            os.remove(p)


def precursor(pt, cfg, ph, runner, theta_target):
    """The flat-bed flow at the Ubar of theta_target; returns (case, time, Ubar)."""
    fl = cfg["flow"]
    pre = os.path.join(pt, "precursor")
    fresh_case(pre, cfg, ph, pt)
    for f in ("constant/ddaProperties", "constant/dynamicMeshDict", "0.orig/pointDisplacement",
              "system/createLandformDict"):
        p = os.path.join(pre, f)
        if os.path.exists(p):
            os.remove(p)
    depth = fl["depth"] * ph.d
    ustar = ph.ustar(theta_target)
    # smooth open channel: Ubar/u* = ln(u* H/nu)/kappa + B - 1/kappa
    ubar = ustar * (math.log(ustar * depth / ph.nu) / 0.41 + 5.0 - 1 / 0.41)
    runner.run([PY, PRECURSOR, "mesh", ".", "--depth", g(depth), "--ny", str(fl["ny"]),
                "--dyBed", g(ph.d), "--yFlat", g(ph.d)], pre, "precursorMesh")
    shutil.copytree(os.path.join(pre, "0.orig"), os.path.join(pre, "0"))
    sub(os.path.join(pre, "0", "U"), r"^internalField\s+uniform\s+\([^)]*\);",
        "internalField   uniform (%s 0 0);" % g(ubar))
    runner.run(["blockMesh"], pre, "blockMesh")
    dt = 0.3 * ph.tg
    t1 = fl["precursorTime"] * ph.tg
    fv_options(pre, ubar)
    control_dict(pre, "pisoFoam", t1, dt, t1)
    runner.run(["pisoFoam"], pre, "pisoFoam.1")
    # u*^2 = gradP depth at equilibrium (meanVelocityForce's kinematic pressure
    # gradient balances the bed's shear); then u* ~ Ubar for the second part
    props = os.path.join(pre, times_of(pre)[-1][1], "uniform", "momentumSourceProperties")
    grad = float(re.search(r"gradient\s+([^;]+);", open(props).read()).group(1))
    ubar *= ustar / math.sqrt(grad * depth)
    fv_options(pre, ubar)
    control_dict(pre, "pisoFoam", 1.25 * t1, dt, 1.25 * t1)
    runner.run(["pisoFoam"], pre, "pisoFoam.2")
    tname = times_of(pre)[-1][1]
    runner.run(["postProcess", "-func", "writeCellCentres", "-time", tname], pre, "cellCentres")
    return pre, tname, ubar


def parse_summary(log):
    m = re.search(r"toes (\S+) (\S+) m, crest \((\S+), (\S+)\) m, h = (\S+) m.*cells \d+ x \d+ = (\d+)",
                  open(log).read())
    if not m:
        raise PointError("no landformChannel summary in " + log)
    return dict(toeUp=float(m.group(1)), toeDown=float(m.group(2)), xCrest=float(m.group(3)),
                yCrest=float(m.group(4)), h=float(m.group(5)), cells=int(m.group(6)))


def reference_faces(bed_shear, cfg, ph):
    """The bed faces of the approach-flow window: [(x, y, z, area)]."""
    lo, hi = (v * ph.d for v in cfg["flow"]["reference"])
    faces = [(float(r["x"]), float(r["y"]), float(r["z"]), float(r["area"]))
             for r in read_csv(bed_shear) if lo <= float(r["x"]) <= hi]
    if not faces:
        raise PointError("no bed face in the reference window %g..%g m" % (lo, hi))
    return faces


def ustar_window(bed_shear, faces):
    """Area-weighted mean |tau| over the reference faces -> u*_0."""
    xs = {round(f[0], 12) for f in faces}
    s = a = 0.0
    for r in read_csv(bed_shear):
        if round(float(r["x"]), 12) in xs:
            area = float(r["area"])
            s += area * math.sqrt(float(r["tauX"]) ** 2 + float(r["tauY"]) ** 2 + float(r["tauZ"]) ** 2)
            a += area
    return math.sqrt(s / a)


def heap_case(pt, cfg, ph, runner, pre, pre_time, ubar, alpha):
    """Heap, channel, mapped flow, spin-up with the grains fixed."""
    fl = cfg["flow"]
    heap = os.path.join(pt, "heap")
    fresh_case(heap, cfg, ph, pt)
    cl = os.path.join(heap, "system", "createLandformDict")
    sub(cl, r"^alpha\s+[^;]*;", "alpha       %s;" % g(alpha))
    sub(cl, r"^d\s+[^;]*;", "d           %s;" % g(ph.d))
    sub(cl, r"^nBase\s+[^;]*;", "nBase       %d;" % cfg["nBase"])
    dp = os.path.join(heap, "constant", "ddaProperties")
    sub(dp, r"^(\s*moveBed\s+)[a-z]+;", r"\g<1>no;")
    os.rename(os.path.join(heap, "constant", "dynamicMeshDict"), os.path.join(pt, "dynamicMeshDict"))
    os.rename(os.path.join(heap, "0.orig", "pointDisplacement"), os.path.join(pt, "pointDisplacement"))
    shutil.copytree(os.path.join(heap, "0.orig"), os.path.join(heap, "0"))
    runner.run(["createLandform"], heap, "createLandform")
    D = ph.d
    runner.run([PY, CHANNEL, ".", "--upstream", g(fl["upstream"] * D), "--downstream",
                g(fl["downstream"] * D), "--depth", g(fl["depth"] * D), "--dx", g(fl["dx"] * D),
                "--dxFlat", g(fl["dxFlat"] * D), "--ny", str(fl["ny"]), "--dyBed", g(D), "--summary"],
               heap, "landformChannel")
    geo = parse_summary(os.path.join(heap, "log.landformChannel"))
    lo = fl["reference"][0] * D
    if not (geo["toeUp"] - fl["upstream"] * D < lo and fl["reference"][1] * D < geo["toeUp"]):
        raise PointError("flow reference window (%g %g) d is not on the flat bed upstream"
                         " (toe at %.3g d, inlet at %.3g d)" % (fl["reference"][0], fl["reference"][1],
                                                               geo["toeUp"] / D,
                                                               geo["toeUp"] / D - fl["upstream"]))
    runner.run(["blockMesh"], heap, "blockMesh")
    runner.run(["postProcess", "-func", "writeCellCentres", "-time", "0"], heap, "cellCentres")
    runner.run([PY, PRECURSOR, "map", os.path.relpath(pre, heap), pre_time, ".", "--top",
                g(D + fl["depth"] * D)], heap, "precursorMap")
    discs = os.path.join(heap, "constant", "discs.csv")
    shutil.copy(discs, os.path.join(pt, "discs.free.csv"))
    rows = read_csv(discs)
    with open(discs, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        for r in rows:
            r["fixed"] = "1"
            w.writerow(r)
    t_s = fl["spinUpTime"] * ph.tg
    fv_options(heap, ubar)
    control_dict(heap, "ddaPisoFoam", t_s, fl["courant"] * D / ubar, t_s)
    runner.run(["ddaPisoFoam"], heap, "spinUp")
    tname = times_of(heap)[-1][1]
    bed_shear = os.path.join(heap, tname, "bedShear.csv")
    if not os.path.exists(bed_shear):
        raise PointError("the spin-up wrote no " + bed_shear)
    geo["discs"] = len(rows)
    geo["free"] = sum(1 for r in read_csv(os.path.join(pt, "discs.free.csv")) if r["fixed"] == "0")
    geo["yBase"] = min(float(r["y"]) for r in rows)
    geo["yTop"] = max(float(r["y"]) for r in rows)
    return heap, tname, bed_shear, geo


def one_way(pt, cfg, ph, runner, alpha, bed_shear, name="oneWay"):
    """landformShields with the bed shear of bed_shear: the one-way threshold."""
    ow = os.path.join(pt, name)
    os.makedirs(os.path.join(ow, "system"), exist_ok=True)
    os.makedirs(os.path.join(ow, "constant"), exist_ok=True)
    shutil.copy(os.path.join(pt, "heap", "constant", "ddaProperties"), os.path.join(ow, "constant"))
    open(os.path.join(ow, "system", "controlDict"), "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }\n"
        "application landformShields; startFrom startTime; startTime 0; stopAt endTime;"
        " endTime 0; deltaT 1; writeControl timeStep; writeInterval 1;\n")
    crit = cfg["criterion"]
    open(os.path.join(ow, "system", "landformShieldsDict"), "w").write(
        "FoamFile { version 2.0; format ascii; class dictionary; object landformShieldsDict; }\n"
        "// written by coupledThreshold.py: the one-way threshold of the heap of ../heap\n"
        "alpha (%s);\nd (%s);\nnBase %d;\nfixedBase yes;\nrelativeWidth 0.05;\nmaxRuns 40;\n"
        "nThreads 1;\nknScaled %s;\nsettleTime 10;\nrestTime 2;\nrampTime 1;\nwindow %s;\n"
        "shear\n{\n    profile wallShear;\n    leeFactor 1;\n    wallShear\n    {\n"
        "        d %s;\n        crest 0;\n        reference (%s %s);\n"
        "        tables ((%s \"%s\"));\n    }\n}\n"
        "flux { leaveFraction 0.5; threshold %s; }\n"
        % (g(alpha), g(ph.d), cfg["nBase"], g(cfg["knScaled"]), g(crit["window"]), g(ph.d),
           g(cfg["flow"]["reference"][0]), g(cfg["flow"]["reference"][1]), g(alpha),
           os.path.relpath(bed_shear, ow), g(crit["threshold"])))
    runner.run(["landformShields"], ow, "landformShields")
    rows = read_table(os.path.join(ow, "postProcessing", "landformShields", "0", "landformShields.dat"))
    if len(rows) != 1:
        raise PointError("landformShields wrote %d rows" % len(rows))
    return rows[0]


def gates_of(geo, cfg, ph):
    """Flux gates d/4 + k spacing from the crest's lattice column: midway
    between the lattice columns (every d/2) for spacing d/2, over the heap."""
    sp = cfg["criterion"]["gateSpacing"] * ph.d
    lo, hi = geo["toeUp"], geo["toeDown"]
    k0 = math.ceil((lo - 0.25 * ph.d) / sp)
    out = []
    k = k0
    while 0.25 * ph.d + k * sp < hi:
        out.append(0.25 * ph.d + k * sp)
        k += 1
    return out


def coupled_case(pt, name, heap, t_name, ph, gates, ubar, scale, end, dt, write, probes):
    """A two-way coupled run from the spin-up at heap/t_name."""
    run = os.path.join(pt, name)
    if os.path.exists(run):
        shutil.rmtree(run)
    os.makedirs(run)
    shutil.copytree(os.path.join(heap, "constant"), os.path.join(run, "constant"))
    shutil.copytree(os.path.join(heap, "system"), os.path.join(run, "system"))
    shutil.copytree(os.path.join(heap, t_name), os.path.join(run, t_name))
    for f in ("discs.csv", "contacts.csv", "ddaState.csv", "flightForces.csv", "flightState.csv",
              "grainForces.csv", "bedShear.csv"):
        p = os.path.join(run, t_name, f)
        if os.path.exists(p):
            os.remove(p)
    shutil.copy(os.path.join(pt, "discs.free.csv"), os.path.join(run, "constant", "discs.csv"))
    shutil.copy(os.path.join(pt, "dynamicMeshDict"), os.path.join(run, "constant"))
    shutil.copy(os.path.join(pt, "pointDisplacement"), os.path.join(run, t_name))
    dp = os.path.join(run, "constant", "ddaProperties")
    sub(dp, r"^(\s*moveBed\s+)[a-z]+;", r"\g<1>yes;")
    sub(dp, r"^(\s*fluxGates\s+)\([^)]*\);", r"\g<1>(%s);" % " ".join(repr(x) for x in gates))
    fv_options(run, ubar, scale)
    probe_text = " ".join("(%r %r %r)" % (x, y, z) for x, y, z, _ in probes)
    functions = (
        "    wallShearStress { type wallShearStress; libs (\"libfieldFunctionObjects.so\");"
        " patches (bed); writeControl writeTime; log false; }\n"
        "    referenceShear { type patchProbes; libs (\"libsampling.so\"); patches (bed);"
        " fields (wallShearStress); probeLocations (%s); writeControl timeStep;"
        " writeInterval 1; }\n" % probe_text)
    control_dict(run, "ddaPisoFoam", end, dt, write, functions)
    return run


def read_rows(path, done=0):
    """Rows of a whitespace table after its '#' lines: (header names, rows)."""
    names, rows = None, []
    if not os.path.exists(path):
        return names, rows
    with open(path) as f:
        for line in f:
            if line.startswith("#"):
                if names is None:
                    names = line[1:].split()
                continue
            if line.endswith("\n") and line.strip():
                rows.append([float(v) for v in line.split()])
    return names, rows


class Series:
    """The coupled run's per-step theta(t) (patchProbes) and gate counts
    (sedimentFlux.dat), and the window count of the criterion."""

    def __init__(self, run, t_name, probes, ph):
        self.flux = os.path.join(run, "postProcessing", "ddaCoupling", t_name, "sedimentFlux.dat")
        self.probe = os.path.join(run, "postProcessing", "referenceShear", t_name, "wallShearStress")
        self.coupling = os.path.join(run, "postProcessing", "ddaCoupling", t_name, "coupling.dat")
        self.areas = [a for *_, a in probes]
        self.ph = ph

    def counts(self):
        """[(t, [N_g])] from sedimentFlux.dat."""
        names, rows = read_rows(self.flux)
        if names is None:
            return []
        idx = [i for i, n in enumerate(names) if n.startswith("N_")]
        return [(r[0], [r[i] for i in idx]) for r in rows]

    def thetas(self):
        """{t: theta(u*_0)} from the probes of the reference window."""
        out = {}
        if not os.path.exists(self.probe):
            return out
        for line in open(self.probe):
            if line.startswith("#") or not line.strip():
                continue
            t = float(line.split()[0])
            vecs = re.findall(r"\(([^()]*)\)", line)
            if len(vecs) != len(self.areas):
                continue
            s = sum(a * math.sqrt(sum(float(v) ** 2 for v in vec.split()))
                    for a, vec in zip(self.areas, vecs))
            out[round(t, 12)] = self.ph.theta(math.sqrt(s / sum(self.areas)))
        return out

    def window_counts(self, counts, T):
        """[(t, W)]: W = sum over gates of |N_g(t) - N_g(t - T)| (N = 0 at the start)."""
        out = []
        j = -1
        for i, (t, n) in enumerate(counts):
            while j + 1 < i and counts[j + 1][0] <= t - T + 1e-12 * T:
                j += 1
            base = counts[j][1] if j >= 0 else [0.0] * len(n)
            out.append((t, sum(abs(a - b) for a, b in zip(n, base))))
        return out

    def onset(self, T, n_c):
        """Index of the first step whose window count reaches n_c, or None."""
        counts = self.counts()
        for i, (t, w) in enumerate(self.window_counts(counts, T)):
            if w >= n_c:
                return counts, i
        return counts, None


def ramp_scale(t0, theta_s, theta_1, theta_end, fast, rate, T):
    """Ubar scale table: theta (~Ubar^2) grows by (1 + fast) per T up to
    theta_1, then by (1 + rate) per T up to theta_end."""
    pts = [(t0, 1.0)]
    t = t0
    th = theta_s
    for target, r in ((theta_1, fast), (theta_end, rate)):
        if target <= th:
            continue
        dur = T * math.log(target / th) / math.log(1 + r)
        n = max(1, int(math.ceil(4 * dur / T)))
        for k in range(1, n + 1):
            tk = t + dur * k / n
            pts.append((tk, math.sqrt(th * (target / th) ** (k / n) / theta_s)))
        t += dur
        th = target
    return pts, t


def table_value(table, t):
    """Linear interpolation in [(t, f)], clamped at the ends (as OpenFOAM's table)."""
    if t <= table[0][0]:
        return table[0][1]
    for (t0, f0), (t1, f1) in zip(table, table[1:]):
        if t <= t1:
            return f0 + (f1 - f0) * (t - t0) / (t1 - t0)
    return table[-1][1]


def snapshot(pt, run, t_w, geo, ph):
    """The grains at the onset write time t_w against their start: the table
    of snapshots/alpha<A>_d<D>.csv and the claims' numbers."""
    start = {r["id"]: r for r in read_csv(os.path.join(pt, "discs.free.csv"))}
    now = {r["id"]: r for r in read_csv(os.path.join(run, t_w, "discs.csv"))}
    fl = os.path.join(run, t_w, "flightState.csv")
    flying = {r["id"] for r in read_csv(fl) if r["inFlight"] == "1"} if os.path.exists(fl) else set()
    touching = set()
    for r in read_csv(os.path.join(run, t_w, "contacts.csv")):
        touching.add(r["i"])
        if r["wall"] == "0":
            touching.add(r["k"])
    D = ph.d
    table, moved = [], []
    for i, a in start.items():
        b = now[i]
        dx, dy = float(b["x"]) - float(a["x"]), float(b["y"]) - float(a["y"])
        disp = math.hypot(dx, dy) / D
        zeta = (float(a["y"]) - geo["yBase"]) / (geo["yTop"] - geo["yBase"])
        rot = abs(float(b["theta"]) - float(a["theta"])) * 0.5 * D
        rolling = disp > 0 and rot / (disp * D) > 0.5
        lifted = i in flying or (i not in touching and a["fixed"] == "0")
        table.append((i, float(a["x"]), float(a["y"]), float(b["x"]), float(b["y"]), D, disp,
                      a["fixed"], int(lifted)))
        if a["fixed"] == "0" and disp > 0.25:
            moved.append(dict(x=float(a["x"]) / D, zeta=zeta, dy=dy / D, disp=disp,
                              rolling=rolling, lifted=lifted))
    res = dict(moved=len(moved))
    if moved:
        f = max(moved, key=lambda m: m["disp"])
        res.update(first_x=f["x"], first_zeta=f["zeta"], first_upstream=int(f["x"] < -0.25),
                   first_upwards=int(f["dy"] > 0), first_rolling=int(f["rolling"]),
                   first_lifted=int(f["lifted"]))
        top = [m for m in moved if m["zeta"] >= 0.75]
        low = [m for m in moved if m["zeta"] < 0.75]
        res.update(top_moved=len(top), top_lifted=sum(m["lifted"] for m in top),
                   low_moved=len(low), low_rolling=sum(m["rolling"] for m in low),
                   frac_upwards=sum(m["dy"] > 0 for m in moved) / len(moved))
    else:
        res.update(first_x=0, first_zeta=0, first_upstream=0, first_upwards=0, first_rolling=0,
                   first_lifted=0, top_moved=0, top_lifted=0, low_moved=0, low_rolling=0,
                   frac_upwards=0)
    return table, res


def theta_crest(run, t_w, geo, ph):
    """Shields number of the largest |tau| on the heap at t_w."""
    m = 0.0
    for r in read_csv(os.path.join(run, t_w, "bedShear.csv")):
        if geo["toeUp"] <= float(r["x"]) <= geo["toeDown"]:
            m = max(m, math.sqrt(float(r["tauX"]) ** 2 + float(r["tauY"]) ** 2))
    return ph.theta(math.sqrt(m))


def ramp_search(pt, cfg, ph, runner, heap, t_name, t_s, theta_s, theta_ow, ubar, gates, probes,
                n_c, geo):
    """One coupled run per try; a second with a lower start when the onset
    came before the slow part of the ramp."""
    rp = cfg["ramp"]
    start = rp["start"]
    cpu = 0.0
    steps = 0
    for attempt in (1, 2):
        theta_1 = max(theta_s, start * theta_ow)
        scale, t_end = ramp_scale(t_s, theta_s, theta_1, rp["end"] * theta_ow, rp["fastRate"],
                                  rp["rate"], ph.T)
        dt = cfg["flow"]["courant"] * ph.d / (ubar * max(f for _, f in scale))
        write = cfg["criterion"]["writeInterval"] * ph.T
        run = coupled_case(pt, "ramp%d" % attempt, heap, t_name, ph, gates, ubar, scale, t_end, dt,
                           write, probes)
        series = Series(run, t_name, probes, ph)
        state = {}

        def monitor():
            if "onset" not in state:
                counts, i = series.onset(ph.T, n_c)
                if i is None:
                    return False
                state["onset"] = counts[i][0]
            t_on = state["onset"]
            written = [t for t, name in times_of(run)
                       if t >= t_on - 1e-9 * ph.T and os.path.exists(os.path.join(run, name, "discs.csv"))]
            if not written:
                return False
            _, rows = read_rows(series.coupling)
            return bool(rows) and rows[-1][0] > min(written) + 1.5 * dt

        cpu += runner.run(["ddaPisoFoam"], run, "coupled", monitor)
        counts, i = series.onset(ph.T, n_c)
        if i is None:
            raise PointError("no onset by theta = %g (ramp end %g x theta_oneWay): raise ramp.end"
                             % (rp["end"] * theta_ow, rp["end"]))
        t_on = counts[i][0]
        # the steps up to the onset: those after it depend on when the run was stopped
        steps += i + 1
        th = series.thetas()
        ts = sorted(th)
        if t_on - ph.T < t_s + 0.5 * dt:
            raise PointError("onset within the first window of the coupled run (theta_0 = %g):"
                             " lower flow.spinUpTheta" % theta_s)
        t_prev = counts[i - 1][0]
        hi_vals = [th[t] for t in ts if t_on - ph.T < t <= t_on + 1e-12]
        lo_vals = [th[t] for t in ts if t_prev - ph.T - 1e-12 <= t <= t_prev + 1e-12]
        theta_lo, theta_hi = min(lo_vals), max(hi_vals)
        t_slow = t_s + (ph.T * math.log(theta_1 / theta_s) / math.log(1 + rp["fastRate"])
                        if theta_1 > theta_s else 0.0)
        if t_on - ph.T < t_slow and attempt == 1:
            runner.say("onset at %g s, before the slow ramp (%g s): again from %g x theta_oneWay"
                       % (t_on, t_slow, 0.7 * theta_lo / theta_ow))
            start = 0.7 * theta_lo / theta_ow
            continue
        break
    t_w = min((t, name) for t, name in times_of(run)
              if t >= t_on - 1e-9 * ph.T and os.path.exists(os.path.join(run, name, "discs.csv")))
    # the displacement criterion of docs/landform.md, from coupling.dat, up to
    # the snapshot (the run reaches it whenever it is stopped; 0: not by then)
    _, crow = read_rows(series.coupling)
    t_disp = next((r[0] for r in crow if r[7] > 0.5 * ph.d and r[0] <= t_w[0] + 1e-12), None)
    theta_disp = th[min(ts, key=lambda t: abs(t - t_disp))] if t_disp is not None else 0.0
    for t, name in times_of(run):   # a folder being written when the run was stopped
        if t > t_w[0]:
            shutil.rmtree(os.path.join(run, name))
    return dict(run=run, t_on=t_on, t_w=t_w[1], theta_lo=theta_lo, theta_hi=theta_hi,
                theta_disp=theta_disp, crossings=sum(abs(v) for v in counts[i][1]),
                steps=steps, runs=attempt, cpu_search=cpu, ubar=ubar * table_value(scale, t_on),
                dt=dt)


def bisection_search(pt, cfg, ph, runner, heap, t_name, t_s, theta_s, theta_ow, ubar, gates,
                     probes, n_c):
    """Runs at fixed Ubar (half-cosine approach from the spin-up, then held):
    a run moved when n_c crossings happened by its end."""
    bs = cfg["bisection"]
    cpu, steps = 0.0, 0
    lo_t, hi_t = bs["lo"] * theta_ow, bs["hi"] * theta_ow
    k = 0

    def trial(theta_target):
        nonlocal k, cpu, steps
        k += 1
        f = math.sqrt(theta_target / theta_s)
        t_a = t_s + bs["approach"] * ph.T
        scale = [(t_s + (t_a - t_s) * j / 8, 1 + (f - 1) * 0.5 * (1 - math.cos(math.pi * j / 8)))
                 for j in range(9)]
        t_end = t_a + bs["hold"] * ph.T
        dt = cfg["flow"]["courant"] * ph.d / (ubar * max(f, 1))
        run = coupled_case(pt, "bisection%d" % k, heap, t_name, ph, gates, ubar, scale, t_end, dt,
                           t_end, probes)
        series = Series(run, t_name, probes, ph)

        def monitor():
            counts = series.counts()
            return bool(counts) and sum(abs(v) for v in counts[-1][1]) >= n_c

        cpu += runner.run(["ddaPisoFoam"], run, "coupled", monitor)
        counts = series.counts()
        th = series.thetas()
        # the rows up to the first with n_c crossings: those after it depend on
        # when the run was stopped
        reach = next((i for i, (_, n) in enumerate(counts) if sum(abs(v) for v in n) >= n_c), None)
        moved = reach is not None
        steps += reach + 1 if moved else len(counts)
        if moved:
            measured = max(v for t, v in th.items() if t <= counts[reach][0] + 1e-12)
        else:
            measured = min(v for t, v in th.items() if t >= t_end - ph.T - 1e-12)
        runner.say("bisection run %d: target theta %g, measured %g, moved %s"
                   % (k, theta_target, measured, moved))
        return moved, measured

    moved_lo, m_lo = trial(lo_t)
    moved_hi, m_hi = trial(hi_t)
    while moved_lo and k < bs["maxRuns"]:
        hi_t, m_hi, moved_hi = lo_t, m_lo, True
        lo_t /= 4
        moved_lo, m_lo = trial(lo_t)
    while not moved_hi and k < bs["maxRuns"]:
        lo_t, m_lo, moved_lo = hi_t, m_hi, False
        hi_t *= 4
        moved_hi, m_hi = trial(hi_t)
    while (m_hi - m_lo) / (0.5 * (m_hi + m_lo)) > bs["relativeWidth"] and k < bs["maxRuns"]:
        mid = math.sqrt(lo_t * hi_t)
        moved, m = trial(mid)
        if moved:
            hi_t, m_hi = mid, m
        else:
            lo_t, m_lo = mid, m
    if moved_lo or not moved_hi:
        raise PointError("bisection found no bracket in %d runs" % k)
    return dict(theta_lo=m_lo, theta_hi=m_hi, runs=k, cpu_search=cpu, steps=steps)


def run_point(case, cfg, alpha, d, flat, paph, ling_at_d):
    name = "alpha%s_d%s" % (g(alpha), g(d))
    pt = os.path.join(case, "points", name)
    if os.path.exists(pt):
        shutil.rmtree(pt)
    os.makedirs(pt)
    shutil.copytree(os.path.join(case, "constant"), os.path.join(pt, "constant"))
    runner = Runner(os.path.join(pt, "log.point"))
    ph = Physics(cfg, d)
    runner.say("alpha %g deg, d %g m: t_g %.6g s, window T %.6g s, kn %.6g N/m"
               % (alpha, d, ph.tg, ph.T, ph.kn))
    theta_s = cfg["flow"]["spinUpTheta"] * ling_at_d[d]
    pre, pre_t, ubar = precursor(pt, cfg, ph, runner, theta_s)
    heap, t_name, bed_shear, geo = heap_case(pt, cfg, ph, runner, pre, pre_t, ubar, alpha)
    probes = reference_faces(bed_shear, cfg, ph)
    theta_s = ph.theta(ustar_window(bed_shear, probes))
    ow = one_way(pt, cfg, ph, runner, alpha, bed_shear)
    theta_ow = ow["theta"]
    runner.say("spin-up: Ubar %.6g m/s, theta_0 %.6g; one-way theta %.6g" % (ubar, theta_s, theta_ow))
    gates = gates_of(geo, cfg, ph)
    length = cfg["nBase"] * d
    crit = cfg["criterion"]
    # docs/landform.md: q* = N d^2/(T L sqrt((s-1) g d)) >= q*_c
    n_c = max(1, math.ceil(crit["threshold"] * ph.T * length * math.sqrt((ph.s - 1) * ph.gmag * d)
                           / d ** 2 - 1e-9))
    t_s = float(t_name)
    row = dict(alpha=alpha, d=d, theta_oneWay=theta_ow, theta_oneWay_spinUp=theta_ow,
               theta_spinUp=theta_s, theta_oneWay_lo=ow["theta_lo"],
               theta_oneWay_hi=ow["theta_hi"], Re_star_oneWay=ow["Re_star"], N_c=n_c,
               cells=geo["cells"], discs=geo["discs"])
    if cfg["search"] == "bisection":
        res = bisection_search(pt, cfg, ph, runner, heap, t_name, t_s, theta_s, theta_ow, ubar,
                               gates, probes, n_c)
        row.update(theta_disp=0, theta_crest=0, Ubar=0, t_onset=0, crossings=0)
        snap = {}
        row.update({k: 0 for k in COLUMNS if k.startswith(("first_", "top_", "low_"))})
        row.update(moved=0, frac_upwards=0)
    else:
        res = ramp_search(pt, cfg, ph, runner, heap, t_name, t_s, theta_s, theta_ow, ubar, gates,
                          probes, n_c, geo)
        run = res["run"]
        runner.run(["postProcess", "-func", "writeCellCentres", "-time", res["t_w"]], run,
                   "cellCentres")
        table, snap = snapshot(pt, run, res["t_w"], geo, ph)
        out = os.path.join(case, "postProcessing", "coupledThreshold", "0", "snapshots")
        os.makedirs(out, exist_ok=True)
        with open(os.path.join(out, name + ".csv"), "w") as f:
            f.write("# alpha %s d %s t_onset %s t_snapshot %s run %s; positions [m] from the"
                    " crest, displacement [d]\n" % (g(alpha), g(d), g(res["t_on"]), res["t_w"],
                                                    os.path.relpath(run, case)))
            f.write("id,x0,y0,x,y,d,displacement,fixed,lifted\n")
            for r in table:
                f.write("%s,%r,%r,%r,%r,%r,%.6g,%s,%d\n" % r)
        row.update(snap)
        # the one-way threshold with the flow just before the onset window:
        # the heap as released (no grain moved 0.25 d yet), the flow's
        # Reynolds number that of the onset
        before = [(t, n) for t, n in times_of(run) if t < res["t_on"] - ph.T
                  and os.path.exists(os.path.join(run, n, "bedShear.csv"))]
        if before:
            late = one_way(pt, cfg, ph, runner, alpha, os.path.join(run, before[-1][1], "bedShear.csv"),
                           "oneWayOnset")
            row.update(theta_oneWay=late["theta"], theta_oneWay_lo=late["theta_lo"],
                       theta_oneWay_hi=late["theta_hi"], Re_star_oneWay=late["Re_star"])
        row.update(theta_disp=res["theta_disp"], theta_crest=theta_crest(run, res["t_w"], geo, ph),
                   Ubar=res["ubar"], t_onset=res["t_on"] - t_s, crossings=res["crossings"])
    theta = 0.5 * (res["theta_lo"] + res["theta_hi"])
    re_star = ph.Re(theta)
    row.update(theta=theta, theta_lo=res["theta_lo"], theta_hi=res["theta_hi"], Re_star=re_star,
               uStar0=ph.ustar(theta), width=(res["theta_hi"] - res["theta_lo"]) / theta,
               theta_flat=interp_loglog(re_star, *zip(*flat)),
               theta_paphitis=interp_loglog(re_star, *zip(*paph)),
               runs=res["runs"], fluid_steps=res["steps"], cpu_search_s=res["cpu_search"] or 0.0,
               cpu_s=runner.cpu)
    runner.say("theta %.6g [%.6g, %.6g], Re* %.4g, %d run(s), CPU %.1f s (coupled %.1f s)"
               % (theta, res["theta_lo"], res["theta_hi"], re_star, res["runs"], runner.cpu,
                  row["cpu_search_s"]))
    return row


def main():
    case = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    if not PROJECT:
        sys.exit("coupledThreshold.py: source etc/bashrc first (DDAFOAM_PROJECT_DIR)")
    cfg = check_settings(case)
    out = os.path.join(case, "postProcessing", "coupledThreshold", "0")
    for p in (out, os.path.join(case, "points")):
        if os.path.exists(p):
            shutil.rmtree(p)
    os.makedirs(out)
    runner = Runner(os.path.join(case, "log.coupledThreshold"))
    ling_at_d, flat, paph = flat_bed(case, cfg, runner)
    with open(os.path.join(out, "flatBed.dat"), "w") as f:
        f.write("# Re_star theta_ling_rolling Re_star_paphitis theta_paphitis\n"
                "# Ling's flat-bed rolling threshold (lingCriterion) and the Paphitis (2001) fit\n")
        for (r1, t1), (r2, t2) in zip(flat, paph):
            f.write("%.10g %.10g %.10g %.10g\n" % (r1, t1, r2, t2))
    points = [(a, d) for a in cfg["alpha"] for d in cfg["d"]]
    rows, failed = {}, []
    with concurrent.futures.ThreadPoolExecutor(max_workers=cfg["jobs"]) as pool:
        futures = {pool.submit(run_point, case, cfg, a, d, flat, paph, ling_at_d): (a, d)
                   for a, d in points}
        for fut in concurrent.futures.as_completed(futures):
            a, d = futures[fut]
            try:
                rows[(a, d)] = fut.result()
                print("coupledThreshold: alpha %g d %g: theta %.4g [%.4g, %.4g], Re* %.3g, one-way"
                      " %.4g, flat %.4g, CPU %.0f s" % (a, d, rows[(a, d)]["theta"],
                                                         rows[(a, d)]["theta_lo"],
                                                         rows[(a, d)]["theta_hi"],
                                                         rows[(a, d)]["Re_star"],
                                                         rows[(a, d)]["theta_oneWay"],
                                                         rows[(a, d)]["theta_flat"],
                                                         rows[(a, d)]["cpu_s"]), flush=True)
            except PointError as e:
                failed.append((a, d, str(e)))
                print("coupledThreshold: alpha %g d %g FAILED: %s" % (a, d, e), flush=True)
    with open(os.path.join(out, "coupledThreshold.dat"), "w") as f:
        f.write("# " + " ".join(COLUMNS) + "\n")
        f.write("# alpha [deg], d [m]; theta = (theta_lo + theta_hi)/2 with the approach u*_0"
                " (flat bed upstream); theta_flat, theta_paphitis at Re_star; theta_disp at the"
                " first 0.5 d displacement; theta_crest with the largest u* on the heap at the"
                " onset; t_onset [s] from the release; first_x [d from the crest]; cpu_s of the"
                " whole point, cpu_search_s of its coupled runs; search %s\n" % cfg["search"])
        for key in sorted(rows):
            r = rows[key]
            f.write(" ".join(("%d" % r[c]) if isinstance(r[c], int) else ("%.10g" % r[c])
                             for c in COLUMNS) + "\n")
    print("coupledThreshold: wrote %d rows to %s" % (len(rows), os.path.relpath(
        os.path.join(out, "coupledThreshold.dat"), case)))
    if failed:
        sys.exit("coupledThreshold: %d point(s) failed: %s" % (len(failed), "; ".join(
            "alpha %g d %g: %s" % f for f in failed)))


if __name__ == "__main__":
    main()
