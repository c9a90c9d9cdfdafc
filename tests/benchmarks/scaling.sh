#!/bin/bash
#------------------------------------------------------------------------------
# Scaling: cost per step of the library's explicit integrator against
# the number of discs N, on the resting hexagonal heap of peerComparison.sh
# (same scene, law and dt), N from 100 to 100,000. Fits the exponent b of
# cost/step ~ N^b and draws results/scaling.png.
#
#   tests/benchmarks/scaling.sh [-n "100 300 ... 100000"] [-w 3e7] [-r 3] [-c 1] [-p] [-l] [-i] [-I 5]
#     -n  disc counts (each rounded up to a full triangular pile)
#     -w  work per run in disc-steps: steps = clamp(w / N, 100, 20000)
#     -r  repetitions (the fastest is kept)
#     -c  core to pin to
#     -i  also time the energyConsistent integrator (same heap and dt, -I steps at
#         N = 100 ... 10,000; with -p its profile at 10,000 split into Newton assembly,
#         linear solve, ...); appended to the same results file
#     -l  also time src/dda/bench/leanExplicitBench.cpp, the prototype of the proposed
#         optimisations (docs/performance.md), for comparison; it is not the library
#     -p  also profile (perf record) at 1,000, 10,000 and 100,000 discs and print the
#         share of each stage (broad phase, narrow phase, law, force sum, ...)
# Writes results/scaling-<host>.txt and results/scaling.png.
# A benchmark, not a test.
#------------------------------------------------------------------------------
. "$(dirname "$0")/common.sh" || exit 1

sizes="100 300 1000 3000 10000 30000 100000" work=3e7 reps=3 core=1 profile=false lean=false implicit=false implicitSteps=5
bench_options "n:sizes w:work r:reps c:core p=profile l=lean i=implicit I:implicitSteps" "$@"
bench_results scaling

d=0.01 rho=2650 kn=1e6 kt=1e6 mu=0.5 zeta=0.3 dtFraction=0.05
bench_pile $kn $kt $mu $zeta $d $rho $dtFraction

bench_build peerComparisonBench leanExplicitBench
bench=$build/peerComparisonBench
export OMP_NUM_THREADS=1
work_dir=$(mktemp -d /tmp/ddaScaling.XXXXXX)
trap 'rm -rf "$work_dir"' EXIT

{
    echo "# scaling.sh, $(date -u '+%Y-%m-%d %H:%M UTC'), host $host"
    bench_machine; echo "# pinned to core $core"
    echo "# library: $(git -C "$root" rev-parse --short HEAD 2>/dev/null) + working tree; explicit integrator"
    echo "# scene: resting hexagonal pile, base fixed, d=$d kn=$kn kt=$kt mu=$mu zeta=$zeta dt=$DT s"
    echo "# columns: code discs rep steps loop[s] s/step us/(disc-step) peakRSS[MiB] load1 cpu% loopCPU[s] CPU-s/step CPU-us/(disc-step)"
    echo "# loopCPU: the process's CPU time over the step loop (CLOCK_PROCESS_CPUTIME_ID), less disturbed by other processes than the wall clock; the fit uses it"
} >"$out"

for target in $sizes; do
    bench_rows "$target"
    steps=$(awk -v w="$work" -v n="$n" 'BEGIN { s = int(w/n); if (s < 100) s = 100; if (s > 20000) s = 20000; print s }')
    codes=dda; $lean && codes="dda lean"
    for rep in $(seq 1 "$reps"); do
      for code in $codes; do
        exe=$bench; [ "$code" = lean ] && exe=$build/leanExplicitBench
        l0=$(cut -d' ' -f1 /proc/loadavg)
        /usr/bin/time -v -o "$work_dir/time" taskset -c "$core" "$exe" nBase=$nb steps=$steps dt="$DT" \
            d=$d rho=$rho kn=$kn kt=$kt mu=$mu zeta=$zeta >"$work_dir/log" 2>&1 \
            || { echo "scaling: run failed at N=$n"; cat "$work_dir/log"; continue; }
        loop=$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on.*/\1/p' "$work_dir/log")
        rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$work_dir/time")
        cpu=$(sed -n 's/.*Percent of CPU this job got: *\([0-9]*\)%.*/\1/p' "$work_dir/time")
        lcpu=$(sed -n 's/^Loop CPU time \([0-9.eE+-]*\) s.*/\1/p' "$work_dir/log")
        awk -v c="$code" -v n="$n" -v r="$rep" -v s="$steps" -v t="$loop" -v rss="$rss" -v l="$l0" -v cpu="$cpu" -v lc="$lcpu" 'BEGIN {
            printf "%-5s %7d %3d %6d %10.4f %12.4e %10.4f %8.1f %5s %4s %10.4f %12.4e %10.4f\n", c, n, r, s, t, t/s, 1e6*t/(s*n), rss/1024, l, cpu, lc, lc/s, 1e6*lc/(s*n) }' \
            | tee -a "$out"
      done
    done
done

"$py" "$here/scaling.py" "$out" "$here/results/scaling.png" | tee -a "$out"

if $implicit; then
    echo "# energyConsistent, $implicitSteps steps from rest, dt=$DT s: discs CPU-s/step newton-iterations/step CPU-s/(newton iteration) load1" | tee -a "$out"
    for target in 100 300 1000 3000 10000; do
        bench_rows "$target"
        l0=$(cut -d' ' -f1 /proc/loadavg)
        taskset -c "$core" "$bench" integrator=energyConsistent nBase=$nb steps="$implicitSteps" dt="$DT" \
            d=$d rho=$rho kn=$kn kt=$kt mu=$mu zeta=$zeta >"$work_dir/log" 2>&1 \
            || { echo "# scaling: energyConsistent failed at nBase=$nb: $(grep -m1 ERROR "$work_dir/log")" | tee -a "$out"; continue; }
        awk -v nb="$nb" -v s="$implicitSteps" -v l="$l0" '
            /^Loop CPU time/ { c = $4 } /^newton iterations/ { it = $3 }
            END { n = nb*(nb + 1)/2; printf "#   %7d %11.4e %6.2f %11.4e %5s\n", n, c/s, it/s, c/it, l }' "$work_dir/log" | tee -a "$out"
    done
fi

if $profile; then
    command -v perf >/dev/null || { echo "scaling: perf missing, no profile"; exit 0; }
    for target in 1000 10000 100000; do
        bench_rows "$target"
        steps=$(awk -v w=1e7 -v n="$target" 'BEGIN { s = int(w/n); if (s < 100) s = 100; print s }')
        perf record -q -o "$work_dir/perf.data" taskset -c "$core" "$bench" nBase=$nb steps=$steps \
            dt="$DT" d=$d rho=$rho kn=$kn kt=$kt mu=$mu zeta=$zeta >/dev/null 2>&1
        perf report -i "$work_dir/perf.data" --no-children --stdio --sort symbol 2>/dev/null \
            | "$py" "$here/profileShares.py" "$((nb*(nb + 1)/2))" | tee -a "$out"
    done
    if $implicit; then
        nb=141   # 10,011 discs
        perf record -q -o "$work_dir/perf.data" taskset -c "$core" "$bench" integrator=energyConsistent \
            nBase=$nb steps="$implicitSteps" dt="$DT" d=$d rho=$rho kn=$kn kt=$kt mu=$mu zeta=$zeta >/dev/null 2>&1
        echo "# energyConsistent:" | tee -a "$out"
        perf report -i "$work_dir/perf.data" --no-children --stdio --sort symbol 2>/dev/null \
            | "$py" "$here/profileShares.py" "$((nb*(nb + 1)/2))" --implicit | tee -a "$out"
    fi
fi
