#!/bin/bash
#------------------------------------------------------------------------------
# The energy-consistent integrator's cost per simulated second on a
# stiff heap (kn = kt = 1e10 N/m) against the explicit one's, at the same
# accuracy. The resting hexagonal heap of peerComparison.sh (base fixed, d =
# 0.01 m, mu = 0.5, zeta = 0.3, gravity), nBase rows, run for a simulated time T
# by both integrators at several dt; the error of each run is the largest
# distance of a grain from its place in a fine explicit reference run (dt_ref),
# over d and over the reference's largest settlement.
#
#   tests/benchmarks/stiffHeap.sh [-b 14] [-T 1e-4] [-c 1]
#       [-e "8e-8 4e-8 2e-8"] [-i "2e-8 4e-8 8e-8 4e-7 2e-6 1e-5"] [-f 1e-8]
#     -b  nBase (14: 105 discs)     -T  simulated time [s]
#     -e  explicit dts [s]          -i  energyConsistent dts [s]
#     -f  dt of the explicit reference [s]
# Writes results/stiffHeap-<host>.txt. A benchmark, not a test.
#------------------------------------------------------------------------------
. "$(dirname "$0")/common.sh" || exit 1

nb=14 T=1e-4 core=1 dtsE="8e-8 4e-8 2e-8" dtsI="2e-8 4e-8 8e-8 4e-7 2e-6 1e-5" dtRef=1e-8
while getopts "b:T:c:e:i:f:h" opt; do
    case "$opt" in
    b) nb=$OPTARG ;; T) T=$OPTARG ;; c) core=$OPTARG ;;
    e) dtsE=$OPTARG ;; i) dtsI=$OPTARG ;; f) dtRef=$OPTARG ;;
    h) bench_help; exit 0 ;;
    *) exit 2 ;;
    esac
done
bench_results stiffHeap
d=0.01 rho=2650 kn=1e10 kt=1e10 mu=0.5 zeta=0.3
bench_pile $kn $kt $mu $zeta $d $rho 1   # TC

bench_build peerComparisonBench
bench=$build/peerComparisonBench
export OMP_NUM_THREADS=1
bench_work ddaStiff

steps_for() { awk -v T="$T" -v dt="$1" 'BEGIN { printf "%d", T/dt + 0.5 }'; }

# run INTEGRATOR DT -> raw line (and the final state in $work/INTEGRATOR-DT.final)
run() {
    local integ=$1 dt=$2 steps log=$work/$1-$2.log
    steps=$(steps_for "$dt")
    local l0; l0=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -v -o "$log.time" taskset -c "$core" "$bench" integrator="$integ" nBase="$nb" \
        steps="$steps" dt="$dt" d=$d rho=$rho kn=$kn kt=$kt mu=$mu zeta=$zeta \
        out="$work/$integ-$dt.final" >"$log" 2>&1
    local rc=$?
    local loop done n newton err motion
    read -r loop done n < <(sed -n 's/^Loop time of \([0-9.eE+-]*\) on 1 procs for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 \2 \3/p' "$log")
    newton=$(sed -n 's/^newton iterations \([0-9]*\).*/\1/p' "$log")
    local lcpu; lcpu=$(sed -n 's/^Loop CPU time \([0-9.eE+-]*\) s.*/\1/p' "$log")
    if [ "$rc" -ne 0 ] || [ "${done:-0}" -ne "$steps" ]; then
        echo "$integ $dt FAILED after ${done:-?} of $steps steps: $(grep -m1 ERROR "$log")"
        return
    fi
    err=$("$py" "$here/peer/pile.py" compare "$nb" $d $rho "$work/ref.final" "$work/$integ-$dt.final")
    motion=$("$py" "$here/peer/pile.py" analyse "$nb" $d $rho "$work/$integ-$dt.final")
    awk -v i="$integ" -v dt="$dt" -v tc="$TC" -v s="$steps" -v t="$loop" -v T="$T" -v nw="${newton:-0}" \
        -v e="$err" -v m="$motion" -v l="$l0" -v lc="$lcpu" 'BEGIN { split(e, ee, " "); split(m, mm, " ");
        printf "%-16s %9.2e %8.3f %7d %10.4f %10.4f %11.4e %8.2f %12s %12s %12s %5s\n",
               i, dt, dt/tc, s, t, lc, lc/T, nw/s, ee[1], ee[2], mm[2], l }'
}

{
    echo "# stiffHeap.sh, $(date -u '+%Y-%m-%d %H:%M UTC'), host $host, core $core"
    bench_machine
    echo "# library: $(git -C "$root" rev-parse --short HEAD 2>/dev/null) + working tree"
    echo "# heap nBase=$nb ($((nb*(nb + 1)/2)) discs), kn=$kn kt=$kt mu=$mu zeta=$zeta, t_c=$TC s, T=$T s"
    echo "# reference: explicit, dt=$dtRef s; error = max_i |x_i - x_i,ref| (over d, and over the reference's largest settlement)"
    echo "# columns: integrator dt[s] dt/t_c steps loop[s] loopCPU[s] cost[CPU s per simulated s] newton/step err/d err/settlement KE[J] load1"
} >"$out"

taskset -c "$core" "$bench" integrator=explicit nBase="$nb" steps="$(steps_for "$dtRef")" dt="$dtRef" \
    d=$d rho=$rho kn=$kn kt=$kt mu=$mu zeta=$zeta out="$work/ref.final" >"$work/ref.log" 2>&1 \
    || { echo "stiffHeap: reference run failed"; cat "$work/ref.log"; exit 1; }
echo "# reference: $(grep '^Loop time' "$work/ref.log"); largest settlement/d and KE: $("$py" "$here/peer/pile.py" analyse "$nb" $d $rho "$work/ref.final")" | tee -a "$out"

for dt in $dtsE; do run explicit "$dt" | tee -a "$out"; done
for dt in $dtsI; do run energyConsistent "$dt" | tee -a "$out"; done
echo "stiffHeap: results in $out"
