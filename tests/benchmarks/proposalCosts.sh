#!/bin/bash
#------------------------------------------------------------------------------
# Prices the proposals of docs/performance.md one at a time, with the
# prototype src/dda/bench/leanExplicitBench.cpp switched back to the library's
# choices (rebuildEveryStep=1: pair list rebuilt every step as the library's
# broad phase is; hypot=1: gap with std::hypot as NarrowPhase.cpp), against the
# library's explicit integrator (peerComparisonBench), on the heap of
# peerComparison.sh. CPU time of the step loop, fastest of -r repetitions.
#
#   tests/benchmarks/proposalCosts.sh [-n 5000] [-s 2000] [-r 3] [-c 1]
# Appends to results/proposalCosts-<host>.txt. A benchmark, not a test.
#------------------------------------------------------------------------------
. "$(dirname "$0")/common.sh" || exit 1
target=5000 steps=2000 reps=3 core=1
while getopts "n:s:r:c:h" opt; do
    case "$opt" in
    n) target=$OPTARG ;; s) steps=$OPTARG ;; r) reps=$OPTARG ;; c) core=$OPTARG ;;
    h) bench_help; exit 0 ;;
    *) exit 2 ;;
    esac
done
bench_results proposalCosts
d=0.01 rho=2650 kn=1e6 kt=1e6 mu=0.5 zeta=0.3
bench_pile $kn $kt $mu $zeta $d $rho 0.05
bench_build peerComparisonBench leanExplicitBench
bench_rows "$target"
export OMP_NUM_THREADS=1

variants=("library|peerComparisonBench|"
          "prototype, all proposals|leanExplicitBench|"
          "prototype, broad phase every step|leanExplicitBench|rebuildEveryStep=1"
          "prototype, std::hypot|leanExplicitBench|hypot=1"
          "prototype, both|leanExplicitBench|rebuildEveryStep=1 hypot=1")
declare -A best=()
for rep in $(seq 1 "$reps"); do
    for v in "${variants[@]}"; do
        IFS='|' read -r name exe extra <<<"$v"
        # shellcheck disable=SC2086
        c=$(taskset -c "$core" "$build/$exe" nBase=$nb steps=$steps dt="$DT" d=$d rho=$rho \
                kn=$kn kt=$kt mu=$mu zeta=$zeta $extra | sed -n 's/^Loop CPU time \([0-9.eE+-]*\) s.*/\1/p')
        if [ -z "${best[$name]}" ] || awk -v a="$c" -v b="${best[$name]}" 'BEGIN { exit !(a < b) }'; then
            best[$name]=$c
        fi
    done
done
{
    echo "# proposalCosts.sh, $(date -u '+%Y-%m-%d %H:%M UTC'), host $host, core $core, load1 $(cut -d' ' -f1 /proc/loadavg)"
    echo "# $((nb*(nb + 1)/2)) discs, $steps steps, library $(git -C "$root" rev-parse --short HEAD) + working tree; CPU s of the loop (fastest of $reps), us per disc-step"
    for v in "${variants[@]}"; do
        IFS='|' read -r name exe extra <<<"$v"
        awk -v n="$name" -v c="${best[$name]}" -v N="$((nb*(nb + 1)/2))" -v s="$steps" \
            'BEGIN { printf "%-36s %9.4f s %8.4f us\n", n, c, 1e6*c/(N*s) }'
    done
} | tee -a "$out"
