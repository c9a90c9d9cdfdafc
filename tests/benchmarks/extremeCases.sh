#!/bin/bash
#------------------------------------------------------------------------------
# Stiff and extreme cases: sweeps kn (1e3 ... 1e14 N/m), a stiff
# heap (kn 1e12) with energyConsistent far above the explicit step, the density
# ratio (1.01 ... 20), the grain size (1 um ... 1 m), the disc count (1 ...
# 20,000) and u* near the threshold (0.99 ... 1.01), and reports for each point
# accurate / inaccurate (with the error) / stopped (with the message); see
# src/dda/bench/extremeCasesBench.cpp for the scenes and tolerances. Every run
# is watched by a dda::StabilityGuard with its defaults. Then checks that no
# output (the tables and the final state of every run, writeDiscsCsv) holds
# NaN or Inf.
#
#   tests/benchmarks/extremeCases.sh [-c 1] [-s "kn knHeap density diameter count nearThreshold"]
# Writes results/extremeCases-<host>.txt (raw) and results/extremeCases-<host>-table.txt.
# The library is built from $DDA_SRC (default src/dda) into $DDA_BENCH_BUILD
# (default build/bench). A benchmark, not a test.
#------------------------------------------------------------------------------
. "$(dirname "$0")/common.sh" || exit 1

core=1 sweeps="kn knHeap density diameter count nearThreshold"
while getopts "c:s:h" opt; do
    case "$opt" in
    c) core=$OPTARG ;; s) sweeps=$OPTARG ;;
    h) bench_help; exit 0 ;;
    *) exit 2 ;;
    esac
done
bench_results extremeCases
src=${DDA_SRC:-$root/src/dda}
bench_build extremeCasesBench
bench=$build/extremeCasesBench
bench_work ddaExtreme

{
    echo "# extremeCases.sh $(date -u '+%Y-%m-%d %H:%M UTC'), host $host, $(nproc --all) CPUs, core $core"
    if [ "$src" = "$root/src/dda" ]; then
        echo "# library: $src (commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null) + working tree of the time)"
    else
        echo "# library: $src (DDA_SRC, not this checkout; commit $(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo unknown))"
    fi
    echo "# load before: $(cat /proc/loadavg)"
} >"$out"
for s in $sweeps; do
    taskset -c "$core" "$bench" "$s" "$work" >>"$out" 2>&1 || echo "# $s: exit code $?" >>"$out"
    echo "# load after $s: $(cat /proc/loadavg)" >>"$out"
done
# no NaN / Inf anywhere: the tables and every final state written
nfiles=$(ls "$work" | wc -l)
bad=$(grep -liwE 'nan|-?inf(inity)?' "$out" "$work"/* 2>/dev/null | wc -l)
echo "# NaN/Inf check: $nfiles state files + this file scanned, $bad with NaN or Inf" >>"$out"
echo "# done $(date -u '+%H:%M UTC')" >>"$out"
"$py" "$here/extremeCases.py" "$out" || exit 1
[ "$bad" = 0 ] || { echo "extremeCases: NaN or Inf in $bad output files" 1>&2; exit 1; }
echo "extremeCases: wrote $out"
