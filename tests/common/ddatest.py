"""The pieces every case test's check script needs: one PASS/FAIL line per
check with a count of the failures and the exit status that goes with it,
and the tables ddaFoam writes read by their header names, so that a new
column never shifts what a check reads.

    from ddatest import check, finish, read_table, coupling_table
    check("grainMoves", moved > 0.5 * d, f"displaced {moved / d:.3g} d")
    finish()                      # exit 1 when any check failed
"""
import os
import re
import shutil
import subprocess
import sys

failed = 0


def check(name, ok, detail):
    """Print 'PASS name: detail' or 'FAIL name: detail'; count a failure."""
    global failed
    print(("PASS " if ok else "FAIL ") + name + ": " + detail)
    failed += 0 if ok else 1
    return ok


def finish():
    """Exit 1 when any check failed, 0 otherwise."""
    sys.exit(1 if failed else 0)


def _value(word):
    try:
        return float(word)
    except ValueError:
        return word


def read_table(path):
    """A whitespace table whose first '#' line names the columns (coupling.dat,
    sedimentFlux.dat, energy.dat, summary.dat): a list of dicts by column
    name, floats where the word is a number, the word otherwise. Later '#'
    lines and blank lines are skipped."""
    return read_table_header(path)[1]


def read_table_header(path):
    """read_table's (column names, rows, number of '#' lines)."""
    names, rows, comments = None, [], 0
    with open(path) as f:
        for line in f:
            words = line.split()
            if not words:
                continue
            if words[0].startswith("#"):
                comments += 1
                if names is None:
                    names = line.lstrip()[1:].split()
                continue
            if names is None:
                raise ValueError(f"{path}: data before the '#' header line")
            if len(words) != len(names):
                raise ValueError(f"{path}: {len(words)} values in a row, {len(names)} column names")
            rows.append({n: _value(w) for n, w in zip(names, words)})
    if names is None:
        raise ValueError(f"{path}: no '#' header line")
    return names, rows, comments


def run_app(app, case, timeout):
    """app -case case: (exit code, stdout and stderr together)."""
    p = subprocess.run([app, "-case", case], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                       universal_newlines=True, timeout=timeout)
    return p.returncode, p.stdout


def copy_case(case, dst):
    """A copy of the case folder case at dst without its outputs (postProcessing, log.*)."""
    shutil.copytree(case, dst, ignore=shutil.ignore_patterns("postProcessing", "log.*"))
    return dst


def edit(path, pattern, repl):
    """Replace the first line match of the regular expression pattern in the
    file path (a dictionary entry, say) by repl; an error when none matches."""
    with open(path) as f:
        text = f.read()
    new, n = re.subn(pattern, repl, text, count=1, flags=re.M)
    if n != 1:
        raise RuntimeError("%s: no match for %r" % (path, pattern))
    with open(path, "w") as f:
        f.write(new)


def written_times(case, file="discs.csv"):
    """The time folders of a case after 0 that hold file, as their names, in
    increasing time."""
    def time(name):
        try:
            return float(name)
        except ValueError:
            return -1.0
    found = sorted((time(n), n) for n in os.listdir(case) if time(n) > 0)
    return [n for _, n in found if os.path.isfile(os.path.join(case, n, file))]


def coupling_table(case, time="0"):
    """postProcessing/ddaCoupling/<time>/coupling.dat of a case, by column name."""
    return read_table(os.path.join(case, "postProcessing", "ddaCoupling", time, "coupling.dat"))


def check_same_coupled_run(serial, parallel, d):
    """The coupled runs of the case folders serial and parallel, compared
    step by step through their coupling.dat: the loose grain (diameter d)
    moves by 0.5 to 5 d, both take the same fluid steps with the same
    sub-step counts, and the displacement and u* agree to 1e-9 (of d, of
    the largest u*) at every step."""
    s, p = coupling_table(serial), coupling_table(parallel)
    moved = s[-1]["maxDisplacement"]
    check("grainMoves", 0.5 * d < moved < 5 * d,
          f"loose grain displaced {moved / d:.3g} d by t = {s[-1]['time']:g} s")
    check("sameSteps", len(s) == len(p) and all(a["substeps"] == b["substeps"] for a, b in zip(s, p)),
          f"{len(s)} and {len(p)} fluid steps, same sub-step counts")
    eDisp = max(abs(a["maxDisplacement"] - b["maxDisplacement"]) for a, b in zip(s, p)) / d
    eU = max(abs(a["maxUStar"] - b["maxUStar"]) for a, b in zip(s, p)) / max(a["maxUStar"] for a in s)
    check("sameTrajectoryEveryStep", eDisp < 1e-9 and eU < 1e-9,
          f"max |displacement difference| {eDisp:.1e} d, max u* difference {eU:.1e} of the largest u*")
