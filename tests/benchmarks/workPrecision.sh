#!/bin/bash
#------------------------------------------------------------------------------
# Work-precision study: error against CPU time of the explicit and
# energyConsistent integrators for dt from well below to well above the
# explicit critical step (explicitCriticalStep), on five scenes with known
# answers (src/dda/bench/workPrecisionBench.cpp says what each error is):
# impact, slideRoll, slope, threshold, heapRest, heapSettle. Each point is
# the best CPU time of 3 runs (CLOCK_PROCESS_CPUTIME_ID, one core).
#
#   tests/benchmarks/workPrecision.sh [-c 1] [-r 3] [-q] [-s "impact ..."]
#     -c  core to pin to    -r  repetitions
#     -q  quick look: 1 rep, 3 dts per curve, written to ${TMPDIR:-/tmp}/workPrecision-quick
#     -s  scenes (default: all six)
# Writes results/workPrecision-<host>.txt (raw lines + load) and, through
# workPrecision.py, results/workPrecision-<scene>.png and the tables
# results/workPrecision-<host>-tables.txt. A benchmark, not a test.
# The library is built from $DDA_SRC (default src/dda of this checkout) into
# $DDA_BENCH_BUILD (default build/bench).
#------------------------------------------------------------------------------
. "$(dirname "$0")/common.sh" || exit 1

core=1 reps=3 quick=0 scenes="impact slideRoll slope threshold heapRest heapSettle"
while getopts "c:r:qs:h" opt; do
    case "$opt" in
    c) core=$OPTARG ;; r) reps=$OPTARG ;; q) quick=1; reps=1 ;; s) scenes=$OPTARG ;;
    h) bench_help; exit 0 ;;
    *) exit 2 ;;
    esac
done
resdir=$here/results
# a quick look never overwrites the committed results
[ "$quick" = 1 ] && resdir=${TMPDIR:-/tmp}/workPrecision-quick
bench_results workPrecision "$resdir"

src=${DDA_SRC:-$root/src/dda}
bench_build workPrecisionBench
bench=$build/workPrecisionBench
export OMP_NUM_THREADS=1

# dt / dtCrit per scene and integrator (explicit is refused above its safety factor 0.3,
# explicitSF1 above 1: the refused points are recorded, not plotted)
grid() {   # scene integrator
    local s=$1 i=$2
    if [ "$quick" = 1 ]; then
        case $i in explicit) echo "0.03 0.3 1" ;; explicitSF1) echo "0.9" ;; *) echo "0.1 1 10" ;; esac
        return
    fi
    case $i in
    explicitSF1) echo "0.5 0.7 0.9 1 3" ;;
    explicit)
        case $s in
        impact) echo "0.003 0.01 0.03 0.1 0.3 1 3" ;;
        threshold) echo "0.03 0.1 0.3 1" ;;
        *) echo "0.01 0.03 0.1 0.3 1" ;;
        esac ;;
    energyConsistent)
        case $s in
        impact) echo "0.003 0.01 0.03 0.1 0.3 1 3 10 30 100" ;;
        threshold) echo "0.1 0.3 1 3 10 30" ;;
        heapRest|heapSettle) echo "0.1 0.3 1 3 10 30" ;;
        *) echo "0.01 0.03 0.1 0.3 1 3 10 30 100" ;;
        esac ;;
    esac
}

{
    echo "# workPrecision.sh $(date -u '+%Y-%m-%d %H:%M UTC'), host $host, $(nproc --all) CPUs, core $core, reps $reps"
    if [ "$src" = "$root/src/dda" ]; then
        echo "# library: $src (commit $(git -C "$root" rev-parse --short HEAD 2>/dev/null) + working tree of the time)"
    else
        echo "# library: $src (DDA_SRC, not this checkout; commit $(git -C "$src" rev-parse --short HEAD 2>/dev/null || echo unknown))"
    fi
    echo "# cpu: $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1)"
    echo "# load before: $(cat /proc/loadavg)"
    echo "# case integrator dtOverCrit dt status guard cpu reps e1 e2 e3 e4"
} >"$out"
for s in $scenes; do
    for i in explicit explicitSF1 energyConsistent; do
        for f in $(grid "$s" "$i"); do
            taskset -c "$core" "$bench" "$s" "$i" "$f" "$reps" 20 >>"$out" 2>&1
        done
    done
    echo "# load after $s: $(cat /proc/loadavg)" >>"$out"
done
echo "# done $(date -u '+%H:%M UTC')" >>"$out"
"$py" "$here/workPrecision.py" "$out" "$resdir" || exit 1
echo "workPrecision: wrote $out"
