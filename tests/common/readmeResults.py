#!/usr/bin/env python3
"""The result files README.md's tutorial tables promise, checked against a run.

    readmeResults.py CASE_DIR TUTORIAL     e.g. /tmp/x/case tutorials/channel/flatBed
    readmeResults.py -list TUTORIAL        print the promised paths (patterns)

Reads the "results" column of the table in README.md (and in the README.md of a
tutorial family, tutorials/<family>/README.md, when it has one): every `quoted`
path of the tutorial's row, "as above" taking the row above's. In a path
`{a,b}` stands for both names, `<time>` (or any `<word>`) for any folder name,
and a path that ends in `/` is a folder; paths under docs/ are the project's,
not the case's, and are skipped. Prints one PASS/FAIL line; exit 1 when a
promised file is missing after the tutorial ran in CASE_DIR.
"""
import glob
import os
import re
import sys

projectDir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def tableRows(readme):
    """(case path from the project, results cell) of every table row whose first
    cell names a case; the case column is relative to the README's folder."""
    base = os.path.relpath(os.path.dirname(readme), projectDir)
    rows, previous = [], ""
    with open(readme) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if not line.startswith("|") or len(cells) < 3:
                continue
            name = re.fullmatch(r"`([A-Za-z0-9_/]+)`", cells[0])
            if not name:
                continue
            results = cells[-1]
            if results.startswith("as above") or results.startswith("the same files"):
                results = previous + results
            previous = results
            case = os.path.normpath(os.path.join(base, name.group(1)))
            rows.append((case, results))
    return rows


def expandBraces(path):
    m = re.search(r"\{([^{}]*)\}", path)
    if not m:
        return [path]
    return [q for alt in m.group(1).split(",")
            for q in expandBraces(path[:m.start()] + alt + path[m.end():])]


def promised(tutorial):
    """The case-relative patterns README.md promises for a tutorial."""
    tutorial = os.path.normpath(tutorial)
    readmes = [os.path.join(projectDir, "README.md")]
    family = os.path.join(projectDir, os.path.dirname(tutorial), "README.md")
    if os.path.isfile(family):
        readmes.append(family)
    found, paths = False, []
    for readme in readmes:
        for case, results in tableRows(readme):
            if case != tutorial:
                continue
            found = True
            for p in re.findall(r"`([^`]+)`", results):
                if p.startswith("docs/") or " " in p:
                    continue
                for q in expandBraces(p):
                    if q not in paths:
                        paths.append(q)
    if not found:
        sys.exit("readmeResults.py: no row for %s in %s" % (tutorial, ", ".join(readmes)))
    return paths


def exists(caseDir, pattern):
    globbed = re.sub(r"<[A-Za-z_]+>", "*", pattern.rstrip("/"))
    hits = glob.glob(os.path.join(caseDir, globbed))
    if pattern.endswith("/"):
        hits = [h for h in hits if os.path.isdir(h)]
    return bool(hits)


def main(argv):
    if len(argv) == 3 and argv[1] == "-list":
        print("\n".join(promised(argv[2])))
        return 0
    if len(argv) != 3:
        sys.exit(__doc__)
    caseDir, tutorial = argv[1], argv[2]
    paths = promised(tutorial)
    missing = [p for p in paths if not exists(caseDir, p)]
    name = os.path.basename(os.path.normpath(tutorial))
    if not paths:
        print("FAIL readmeResults(%s): README names no result file" % name)
        return 1
    if missing:
        print("FAIL readmeResults(%s): README names %s, not written by the run"
              % (name, ", ".join(missing)))
        return 1
    print("PASS readmeResults(%s): the %d files README names were written (%s)"
          % (name, len(paths), ", ".join(paths)))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
