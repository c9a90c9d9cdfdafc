#!/bin/bash
#------------------------------------------------------------------------------
# Newton of the energy-consistent integrator on stiff frictional heaps, against
# the explicit integrator (docs/accuracy.md, "Stiff frictional heaps"). The
# hexagonal heap of dda::makeHexPile (spheres d = 1 cm, 2650 kg/m^3, base fixed,
# built at gap 0, kt = kn, mu 0.7, undamped) of 55, 78 and 325 discs, for each kn
# and each dt = factor * dtCrit: 100 energyConsistent steps, then explicit at
# 0.3 dtCrit over the same simulated time (its end state is the reference: the
# heap must agree to 1e-3 d). One line per run from src/dda/bench/
# stiffHeapNewtonBench.cpp (Newton iterations per step: mean, mean over the
# second half, largest; cut steps; whole steps restarted from their pieces,
# converged/all; CPU per simulated second of both; the distance of the end
# states / d).
#
#   tests/benchmarks/stiffHeapNewton.sh [-n "10 12 25"] [-k "1e8 1e10 1e12"]
#       [-f "1 10 100"] [-x "0 0.05 0.1 0.2 0.5"] [-c 1]
#     -n  nBase values (10: 55 discs, 12: 78, 25: 325)   -k  kn [N/m]
#     -f  dt/dtCrit values                         -c  core to pin to
#     -x  highFrequencyDissipation values (chi; default 0 only); with -x also
#         src/dda/bench/stiffHeapNewtonBenchAccuracy for those chi (slides, impact)
# Writes results/stiffHeapNewton-<host>.txt (with -x: stiffHeapNewton-chi-<host>.txt).
# A benchmark, not a test (~3 min).
#------------------------------------------------------------------------------
self=$(readlink -f "$0")
cd "${0%/*}/../.." || exit 1
root=$PWD
here=$root/tests/benchmarks

bases="10 12 25" kns="1e8 1e10 1e12" factors="1 10 100" chis="" core=1
while getopts "n:k:f:x:c:h" opt; do
    case "$opt" in
    n) bases=$OPTARG ;; k) kns=$OPTARG ;; f) factors=$OPTARG ;; c) core=$OPTARG ;;
    x) chis=$OPTARG ;;
    h) sed -n '3,/^#-----/p' "$self"; exit 0 ;;
    *) exit 2 ;;
    esac
done
host=$(hostname -s 2>/dev/null || echo machine)
out=$here/results/stiffHeapNewton-$host.txt
[ -z "$chis" ] || out=$here/results/stiffHeapNewton-chi-$host.txt
mkdir -p "$here/results"

build=${DDA_BENCH_BUILD:-$root/build/bench}
mkdir -p "$build"
{ cmake -S "$root/src/dda" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDDA_BUILD_TESTS=OFF \
    && cmake --build "$build" --target stiffHeapNewtonBench -j 2; } >"$build/log.build" 2>&1 \
    || { echo "stiffHeapNewton: library build failed, see $build/log.build" 1>&2; exit 1; }
bench=$build/stiffHeapNewtonBench

{
    echo "# stiffHeapNewton.sh, $(date -u '+%Y-%m-%d %H:%M UTC'), host $host, core $core"
    echo "# cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc --all) cores"
    echo "# library: $(git -C "$root" rev-parse --short HEAD 2>/dev/null) + working tree"
    echo "# heap: spheres d 0.01 m, 2650 kg/m^3, base fixed, gap 0, kt = kn, mu 0.7, zeta 0; 100 energyConsistent steps"
} >"$out"

for nb in $bases; do
    for kn in $kns; do
        for f in $factors; do
            for chi in ${chis:-0}; do
                line=$(taskset -c "$core" "$bench" nBase="$nb" kn="$kn" factor="$f" chi="$chi" 2>&1 \
                       | head -n 2 | tr '\n' ' ')
                echo "kn=$kn $line (load $(cut -d' ' -f1 /proc/loadavg))" | tee -a "$out"
            done
        done
    done
done
if [ -n "$chis" ]; then
    # the price of chi in accuracy: the slides of docs/accuracy.md and a resolved impact
    cmake --build "$build" --target stiffHeapNewtonBenchAccuracy -j 2 >>"$build/log.build" 2>&1 \
        || { echo "stiffHeapNewton: accuracy bench build failed, see $build/log.build" 1>&2; exit 1; }
    taskset -c "$core" "$build/stiffHeapNewtonBenchAccuracy" $chis | tee -a "$out"
fi
echo "stiffHeapNewton: results in $out"
