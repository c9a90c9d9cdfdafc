#!/usr/bin/env python3
"""README.md against the checkout and the build (tests/readme/Allrun).

    check.py PROJECT_DIR APPBIN LIBBIN

- the `bin/` list of "Environment and build" names every binary the build put
  in APPBIN and every application under applications/ (a folder with Make/),
  and nothing else;
- its `lib/` list names every file in LIBBIN, and nothing else;
- the columns README gives for energy.dat are the header of dda::EnergyLog
  (src/dda/src/io/EnergyLog.cpp), in order;
- every CSV column list README gives (`discs.csv` (`id,x,...`)) is a header
  string the code (src/, tests aside) writes;
- every tutorial (a folder under tutorials/ with an Allrun, the family runners
  aside) is a row of the tutorial table, and every row names one.
Prints one PASS/FAIL line per check; exit 1 on any failure.
"""
import glob
import os
import re
import sys

project, appBin, libBin = sys.argv[1:4]
readme = open(os.path.join(project, "README.md")).read()
failures = 0


def report(name, missing, extra, what):
    global failures
    if missing or extra:
        failures += 1
        parts = (["not in README: " + ", ".join(sorted(missing))] if missing else []) + \
                (["in README only: " + ", ".join(sorted(extra))] if extra else [])
        print("FAIL %s: %s" % (name, "; ".join(parts)))
    else:
        print("PASS %s: %s" % (name, what))


def listAfter(key):
    """The names of README's `key` (a, b, ...) list."""
    m = re.search(r"`%s`\s*\(([^)]*)\)" % re.escape(key), readme)
    if not m:
        return None
    return {w.strip() for w in m.group(1).replace("\n", " ").split(",") if w.strip()}


binList = listAfter("bin/") or set()
built = {f for f in os.listdir(appBin)} if os.path.isdir(appBin) else set()
apps = {os.path.basename(os.path.dirname(m))
        for m in glob.glob(os.path.join(project, "applications", "*", "*", "Make"))}
if not built:
    failures += 1
    print("FAIL readmeBinList: no binaries in %s (build first)" % appBin)
else:
    report("readmeBinList", (built | apps) - binList, binList - (built | apps),
           "the %d binaries built and under applications/ are README's bin/ list" % len(binList))

libList = listAfter("lib/") or set()
libs = {f for f in os.listdir(libBin)} if os.path.isdir(libBin) else set()
report("readmeLibList", libs - libList, libList - libs,
       "the %d libraries built are README's lib/ list" % len(libList))

src = open(os.path.join(project, "src", "dda", "src", "io", "EnergyLog.cpp")).read()
body = re.search(r"EnergyLog::header\(\)\s*\{(.*?)\}", src, re.S).group(1)
header = "".join(re.findall(r'"([^"]*)"', body)).lstrip("# ").split()
m = re.search(r"energy\.dat`\s*\(`([^`]*)`", readme)
documented = m.group(1).split() if m else []
if documented == header:
    print("PASS readmeEnergyColumns: README's energy.dat columns are EnergyLog's %d" % len(header))
else:
    failures += 1
    print("FAIL readmeEnergyColumns: README has %s, EnergyLog::header() %s" % (documented, header))

# Every column list README gives for a CSV file is a header the code writes
csvLists = re.findall(r"`([<>\w/]+\.csv)`\s*\(`([A-Za-z_]+(?:,[A-Za-z_]+)+)`", readme)
sources = ""
for ext in ("C", "H", "cpp", "hpp"):
    for f in glob.glob(os.path.join(project, "src", "**", "*." + ext), recursive=True):
        if os.sep + "tests" + os.sep not in f:
            sources += open(f, errors="replace").read()
unwritten = ["%s (%s)" % (name, cols) for name, cols in csvLists if '"%s\\n' % cols not in sources]
if csvLists and not unwritten:
    print("PASS readmeCsvColumns: the %d CSV column lists of README (%s) are headers the code writes"
          % (len(csvLists), ", ".join(os.path.basename(n) for n, _ in csvLists)))
else:
    failures += 1
    print("FAIL readmeCsvColumns: %s" % ("no header written as %s" % "; ".join(unwritten)
                                          if unwritten else "README gives no CSV column list"))

rows = set(re.findall(r"^\| `(tutorials/[^`]+)` \|", readme, re.M))
cases = {os.path.relpath(os.path.dirname(a), project)
         for a in glob.glob(os.path.join(project, "tutorials", "*", "*", "Allrun"))}
report("readmeTutorialTable", cases - rows, rows - cases,
       "the %d tutorials are the rows of README's table" % len(cases))
sys.exit(1 if failures else 0)
