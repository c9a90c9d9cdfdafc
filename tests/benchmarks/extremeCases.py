#!/usr/bin/env python3
"""Outcome table of extremeCases.sh: results/extremeCases-<host>.txt ->
results/extremeCases-<host>-table.txt (one row per point: sweep, parameter, integrator, dt,
outcome, the key errors, and the message of a stopped or inaccurate run, shortened)."""
import os
import sys

KEYS = {  # sweep -> names of the numbers after the CPU time
    "kn": ["velErr", "|dE|/E0", "overlapErr", "overlap/bound"],
    "knHeap": ["growth/scale", "overlap/d", "KE/scale", "Newton it/step"],
    "density": ["err vs penalty", "err vs Ling60", "theta", "overlap/d", "steps"],
    "diameter": ["err vs penalty", "err vs Ling60", "theta", "overlap/d", "steps"],
    "count": ["growth/scale", "KE/scale", "overlap/d", "discs"],
    "nearThreshold": ["theta/threshold", "moved", "disp/d"],
}


def main():
    raw = sys.argv[1]
    rows = []
    header = []
    for line in open(raw):
        if line.startswith("# ") and rows and rows[-1]["msg"] is None and not line.startswith("# load") \
                and not line.startswith("# NaN") and not line.startswith("# done") and ":" in line[:40] \
                and not line[2:].split(":")[0].strip() in KEYS:
            rows[-1]["msg"] = line[2:].strip()
            continue
        if line.startswith("#"):
            if "load" in line or "NaN" in line or "host" in line or "library" in line:
                header.append(line.rstrip())
            continue
        p = line.split()
        if len(p) < 6:
            continue
        rows.append({"sweep": p[0], "param": p[1], "integ": p[2], "dt": p[3], "outcome": p[4],
                     "cpu": p[5], "vals": p[6:], "msg": None})
    out = os.path.splitext(raw)[0] + "-table.txt"
    with open(out, "w") as f:
        f.write("\n".join(header) + "\n")
        sweep = None
        for r in rows:
            if r["sweep"] != sweep:
                sweep = r["sweep"]
                f.write("\n## %s\n%-24s %-16s %10s %-10s %9s  %s\n" % (sweep, "parameter", "integrator", "dt [s]",
                        "outcome", "CPU [s]", "  ".join("%14s" % k for k in KEYS.get(sweep, []))))
            f.write("%-24s %-16s %10s %-10s %9s  %s\n" % (r["param"], r["integ"], r["dt"], r["outcome"], r["cpu"],
                    "  ".join("%14s" % v for v in r["vals"])))
            if r["msg"]:
                f.write("    -> %s\n" % (r["msg"] if len(r["msg"]) < 420 else r["msg"][:420] + " ..."))
    print("wrote", out)


if __name__ == "__main__":
    main()
