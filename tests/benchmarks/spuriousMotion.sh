#!/bin/bash
#------------------------------------------------------------------------------
# Spurious motion: how much of the resting heap's largest
# displacement after 5,000 steps is fixed by the scene and how much is chaos.
# The heap of peerComparison.sh is run by the library, LAMMPS and LIGGGHTS from
# the same start, and then from starts whose free grains are moved by uniform
# random amounts of at most EPS d (default 1e-12 d = 1e-14 m, far below any
# physical length of the scene: the settlement is 2e-2 d), the same perturbed
# start for all codes (peer/pile.py data ... EPS SEED, peerComparisonBench
# perturb=EPS seed=SEED: one generator). The spread over the seeds is how far a
# round-off-sized difference moves the measure; a difference between codes
# smaller than that spread is not a difference in spurious motion.
#
#   tests/benchmarks/spuriousMotion.sh [-n 20000] [-s 5000] [-e 1e-12]
#                                      [-k "1 2 3 4 5"] [-c 1] [-o FILE]
#                                      [--codes="dda lammps liggghts"]
#     -n  grains (rounded up to a full triangular pile), -s steps, -e EPS,
#     -k  seeds (the unperturbed start is always run first, as seed 0)
#     -c  core to pin to, -o raw results file
#         (default tests/benchmarks/results/spuriousMotion-<host>.txt)
#
# Needs what peerComparison.sh needs. Not a timing: no load condition applies.
# A benchmark, not a test: nothing here runs in tests/Alltest or CI.
#------------------------------------------------------------------------------
. "$(dirname "$0")/common.sh" || exit 1

target=20000 steps=5000 eps=1e-12 seeds="1 2 3 4 5" core=1 out="" codes="dda lammps liggghts"
bench_options "n:target s:steps e:eps k:seeds c:core o:out codes:codes" "$@"
if [ -n "$out" ]; then mkdir -p "$(dirname "$out")"; else bench_results spuriousMotion; fi

d=0.01 rho=2650 kn=1e6 kt=1e6 mu=0.5 zeta=0.3 dtFraction=0.05
bench_pile $kn $kt $mu $zeta $d $rho $dtFraction

build=${DDA_BENCH_BUILD:-$root/build/bench}
[[ " $codes " == *" dda "* ]] && bench_build peerComparisonBench
bench_work spuriousMotion
export OMP_NUM_THREADS=1

bench_rows "$target"
{
    echo "# spuriousMotion.sh, $(date -u '+%Y-%m-%d %H:%M UTC'), host $host"
    echo "# library: $(git -C "$root" rev-parse --short HEAD 2>/dev/null) ($(git -C "$root" status --porcelain -- src/dda | wc -l) changed/new files under src/dda)"
    echo "# scene: peerComparison.sh's heap, nBase=$nb ($((nb*(nb + 1)/2)) grains), dt=$DT s, steps=$steps; start perturbation EPS=$eps d (seed 0: none)"
    echo "# columns: code seed maxDisp/d KE[J] (peer/pile.py analyse of the final state, displacement from the unperturbed start)"
} >"$out"

for seed in 0 $seeds; do
    e=$eps; [ "$seed" = 0 ] && e=0
    "$py" "$here/peer/pile.py" data "$nb" $d $rho "$work/pile.data" "$e" "$seed" || exit 1
    for code in $codes; do
        dump=$work/$code-$seed.final log=$work/$code-$seed.log
        case $code in
        dda) taskset -c "$core" "$build/peerComparisonBench" integrator=explicit nBase="$nb" \
                 steps="$steps" dt="$DT" d=$d rho=$rho kn=$kn kt=$kt mu=$mu zeta=$zeta \
                 perturb="$e" seed="$seed" out="$dump" >"$log" 2>&1 ;;
        lammps|liggghts)
            exe=lmp deck=$here/peer/in.lammps
            [ "$code" = liggghts ] && exe=liggghts deck=$here/peer/in.liggghts
            taskset -c "$core" "$exe" -nocite -log none -in "$deck" -var data "$work/pile.data" \
                -var dump "$dump" -var nsteps "$steps" -var dt "$DT" -var skin "$SKIN" \
                -var kn $kn -var kt $kt -var mu $mu -var cfree "$CFREE" -var cbase "$CBASE" >"$log" 2>&1 ;;
        esac
        printf '%-8s %3d %s\n' "$code" "$seed" "$("$py" "$here/peer/pile.py" analyse "$nb" $d $rho "$dump")" | tee -a "$out"
    done
done

# --- summary: mean, standard deviation, range of the perturbed runs -----------
"$py" - "$out" <<'EOF' | tee -a "$out"
import math, sys
runs = {}
base = {}
for line in open(sys.argv[1]):
    w = line.split()
    if not w or w[0].startswith("#") or w[2] == "nan":
        continue
    if w[1] == "0":
        base[w[0]] = (float(w[2]), float(w[3]))
    else:
        runs.setdefault(w[0], []).append((float(w[2]), float(w[3])))
print("# summary: code  unperturbed maxDisp/d  | perturbed: mean  std  min  max (maxDisp/d)  | KE mean [J]")
for c in sorted(set(base) | set(runs)):
    r = runs.get(c, [])
    if r:
        v = [a for a, _ in r]
        mean = sum(v)/len(v)
        std = math.sqrt(sum((a - mean)**2 for a in v)/(len(v) - 1)) if len(v) > 1 else float("nan")
        ke = sum(b for _, b in r)/len(r)
        print(f"# {c:8s} {base.get(c, (float('nan'),))[0]:.4e} | {mean:.4e} {std:.2e} {min(v):.4e} {max(v):.4e} (n={len(v)}) | {ke:.3e}")
    else:
        print(f"# {c:8s} {base[c][0]:.4e} | -")
EOF
echo "spuriousMotion: results in $out"
