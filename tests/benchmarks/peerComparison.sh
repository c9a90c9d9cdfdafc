#!/bin/bash
#------------------------------------------------------------------------------
# Issue 7, "Side by side with LIGGGHTS and LAMMPS": the same resting hexagonal
# heap run by the DDA library (explicit integrator), LAMMPS (2D, pair granular)
# and LIGGGHTS (one layer of spheres, pair gran hooke/stiffness), one after the
# other on one core.
#
#   tests/benchmarks/peerComparison.sh [-n "1000 5000 20000"] [-s 5000] [-r 3]
#                                      [-c 1] [-o FILE] [--codes="dda lammps liggghts lean"]
#     -n  grain counts (each rounded up to a full triangular pile)
#     -s  steps per run (the same for every code)
#     -r  repetitions of every run; the table keeps the fastest (least disturbed
#         by other processes), the raw file keeps them all
#     -c  the core to pin to (taskset -c)
#     -o  raw results file (default tests/benchmarks/results/peerComparison-<host>.txt)
#     --codes  which to run; "lean" is src/dda/bench/leanExplicitBench.cpp, a prototype of
#         the optimisations proposed in docs/performance.md (same scheme and law as the
#         library's explicit integrator, restructured), NOT the library
#
# Needs: cmake + a C++17 compiler + Eigen (the library), lmp and liggghts on PATH
# (Debian: apt-get install lammps liggghts), /usr/bin/time, taskset, and a
# python3 with nothing beyond the standard library (${DDAFOAM_PYTHON:-/usr/bin/python3}).
# A benchmark, not a test: nothing here runs in tests/Alltest or CI.
#
# Fairness (see tests/benchmarks/README.md and docs/performance.md):
#   same grains (spheres, m = rho pi d^3/6, I = m d^2/10), same positions and ids,
#   same kn, kt, mu, same absolute damping coefficient on every contact, no
#   tangential damping, same dt (a fixed fraction of the contact time), same
#   number of steps, velocity Verlet in all three, neighbour skin = the library's
#   broad-phase margin (0.1 d) checked every step, no output inside the loop
#   (thermo only at the first and last step, final state written after the loop),
#   one MPI rank / one thread, pinned to one core. Rate = grains x steps / loop time.
#------------------------------------------------------------------------------
cd "${0%/*}/../.." || exit 1
root=$PWD
here=$root/tests/benchmarks
py=${DDAFOAM_PYTHON:-/usr/bin/python3}

sizes="1000 5000 20000" steps=5000 reps=3 core=1 out="" codes="dda lammps liggghts lean"
while getopts "n:s:r:c:o:h-:" opt; do
    case "$opt" in
    n) sizes=$OPTARG ;;
    s) steps=$OPTARG ;;
    r) reps=$OPTARG ;;
    c) core=$OPTARG ;;
    o) out=$OPTARG ;;
    -) case "$OPTARG" in codes=*) codes=${OPTARG#codes=} ;; *) echo "unknown --$OPTARG" 1>&2; exit 2 ;; esac ;;
    h) sed -n '3,/^#-----/p' "$0"; exit 0 ;;
    *) exit 2 ;;
    esac
done
host=$(hostname -s 2>/dev/null || echo machine)
out=${out:-$here/results/peerComparison-$host.txt}
mkdir -p "$(dirname "$out")"

# --- scene -------------------------------------------------------------------
d=0.01 rho=2650 kn=1e6 kt=1e6 mu=0.5 zeta=0.3
dtFraction=0.05   # dt = t_c/20, t_c = pi sqrt(m_eff/kn) of two free grains
eval "$("$py" "$here/peer/pile.py" params $kn $kt $mu $zeta $d $rho $dtFraction)" || exit 1

# --- tools -------------------------------------------------------------------
for t in cmake taskset /usr/bin/time; do
    command -v "$t" >/dev/null || { echo "peerComparison: $t is missing" 1>&2; exit 1; }
done
for c in $codes; do
    case $c in
    lammps)   command -v lmp >/dev/null || { echo "peerComparison: lmp missing (apt-get install lammps)" 1>&2; exit 1; } ;;
    liggghts) command -v liggghts >/dev/null || { echo "peerComparison: liggghts missing (apt-get install liggghts)" 1>&2; exit 1; } ;;
    esac
done

build=${DDA_BENCH_BUILD:-$root/build/bench}
if [[ " $codes " == *" dda "* || " $codes " == *" lean "* ]]; then
    mkdir -p "$build"
    { cmake -S "$root/src/dda" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDDA_BUILD_TESTS=OFF \
        && cmake --build "$build" --target peerComparisonBench leanExplicitBench -j "$(nproc)"; } >"$build/log.build" 2>&1 \
        || { echo "peerComparison: library build failed, see $build/log.build" 1>&2; exit 1; }
fi

work=$(mktemp -d /tmp/peerComparison.XXXXXX)
trap 'rm -rf "$work"' EXIT
export OMP_NUM_THREADS=1

load1() { cut -d' ' -f1 /proc/loadavg; }

# launch CODE NBASE STEPS LOG DUMP: one run under /usr/bin/time, pinned
launch() {
    local code=$1 nb=$2 nsteps=$3 log=$4 dump=$5 exe deck
    case $code in
    dda|lean)
        exe=$build/peerComparisonBench
        [ "$code" = lean ] && exe=$build/leanExplicitBench
        /usr/bin/time -v -o "$log.time" taskset -c "$core" "$exe" \
            integrator=explicit nBase="$nb" steps="$nsteps" dt="$DT" d=$d rho=$rho \
            kn=$kn kt=$kt mu=$mu zeta=$zeta out="$dump" >"$log" 2>&1 ;;
    lammps|liggghts)
        exe=lmp deck=$here/peer/in.lammps
        [ "$code" = liggghts ] && exe=liggghts deck=$here/peer/in.liggghts
        /usr/bin/time -v -o "$log.time" taskset -c "$core" "$exe" -nocite -log none -in "$deck" \
            -var data "$work/pile$nb.data" -var dump "$dump" -var nsteps "$nsteps" -var dt "$DT" \
            -var skin "$SKIN" -var kn $kn -var kt $kt -var mu $mu \
            -var cfree "$CFREE" -var cbase "$CBASE" >"$log" 2>&1 ;;
    esac
}

# CPU seconds (user + system) of the process timed into FILE.time
cpuSeconds() {
    awk -F': ' '/User time \(seconds\)|System time \(seconds\)/ { s += $2 } END { printf "%.4f", s }' "$1"
}

# setupCpu CODE NBASE: CPU seconds of a run of 0 steps (start-up, set-up, output, exit)
setupCpu() {
    local log=$work/$1-$2-setup.log
    launch "$1" "$2" 0 "$log" "$work/$1-$2-setup.final"
    cpuSeconds "$log.time"
}

# run CODE NBASE REP SETUPCPU -> one raw line
run() {
    local code=$1 nb=$2 rep=$3 setup=$4 log=$work/$1-$2-$3.log dump=$work/$1-$2-$3.final
    local l0 l1 rc
    l0=$(load1)
    launch "$code" "$nb" "$steps" "$log" "$dump"
    rc=$?
    l1=$(load1)
    local loop rss cpu cpus motion planar=""
    loop=$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on 1 procs for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 \2 \3/p' "$log" | tail -1)
    rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$log.time")
    cpu=$(sed -n 's/.*Percent of CPU this job got: *\([0-9]*\)%.*/\1/p' "$log.time")
    cpus=$(cpuSeconds "$log.time")
    if [ $rc -ne 0 ] || [ -z "$loop" ] || [ ! -s "$dump" ]; then
        echo "$code $nb $rep FAILED rc=$rc load=$l0/$l1 (log follows)"; sed 's/^/#   /' "$log" | tail -20
        return
    fi
    motion=$("$py" "$here/peer/pile.py" analyse "$nb" $d $rho "$dump")
    case $code in
    lammps|liggghts) planar=" neighbourBuilds=$(sed -n 's/^Neighbor list builds = *\([0-9]*\).*/\1/p' "$log" | tail -1)" ;;
    lean) planar=" listBuilds=$(sed -n 's/^list builds \([0-9]*\).*/\1/p' "$log")" ;;
    dda) planar=" listBuilds=$(sed -n 's/^list builds \([0-9]*\).*/\1/p' "$log")" ;;
    esac
    if [ "$code" = liggghts ]; then
        # one layer of spheres: every z must still be exactly 0 (column 7 of the dump)
        planar="$planar zNonZero=$(awk '$1 ~ /^[0-9]+$/ && NF >= 7 && $7 != 0 {n++} END {print n+0}' "$dump")"
    fi
    set -- $loop
    awk -v c="$code" -v nb="$nb" -v r="$rep" -v t="$1" -v s="$2" -v n="$3" -v rss="$rss" \
        -v m="$motion" -v l0="$l0" -v l1="$l1" -v cpu="$cpu" -v cs="$cpus" -v c0="$setup" -v p="$planar" 'BEGIN {
        split(m, mm, " ");
        lc = cs - c0; rc = lc > 0 ? n*s/lc : 0;
        printf "%-8s %6d %3d %6d %6d %10.4f %12.4e %9.1f %12s %12s %5s %5s %4s %10.4f %12.4e%s\n",
               c, n, r, nb, s, t, n*s/t, rss/1024, mm[1], mm[2], l0, l1, cpu, lc, rc, p }'
}

{
    echo "# peerComparison.sh, $(date -u '+%Y-%m-%d %H:%M UTC'), host $host"
    echo "# cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc --all) cores; pinned to core $core; OMP_NUM_THREADS=1, 1 MPI rank"
    echo "# library: $(git -C "$root" rev-parse --short HEAD 2>/dev/null) ($(git -C "$root" status --porcelain -- src/dda | wc -l) changed/new files under src/dda), $(c++ --version | head -1), CMAKE_BUILD_TYPE=Release"
    echo "# lammps: $(lmp -h 2>/dev/null | sed -n 's/^Large-scale[^-]*- //p' | head -1) ($(dpkg-query -W -f '${Version}' lammps 2>/dev/null))"
    echo "# liggghts: $(dpkg-query -W -f '${Version}' liggghts 2>/dev/null)"
    echo "# scene: resting hexagonal pile (dda::makeHexPile), base row fixed, d=$d m rho=$rho kg/m^3 spheres, m=$MASS kg, g=9.81"
    echo "# law: kn=$kn kt=$kt N/m, mu=$mu, zeta=$zeta -> c=$CFREE (free-free) $CBASE (free-base) N s/m, no tangential damping"
    echo "# dt=$DT s = $dtFraction t_c (t_c=$TC s); steps=$steps; skin=$SKIN m checked every step"
    echo "# columns: code grains rep nBase steps loop[s] particle-steps/s peakRSS[MiB] maxDisp/d KE[J] load1(before) load1(after) cpu%(whole process, /usr/bin/time) loopCPU[s] particle-steps/CPU-s"
    echo "# loopCPU = user+system CPU time of the run - that of a 0-step run of the same code and size (start-up, set-up, output): less sensitive to other processes than the wall-clock loop time"
} >"$out"

for target in $sizes; do
    nb=1; while [ $((nb*(nb + 1)/2)) -lt "$target" ]; do nb=$((nb + 1)); done
    "$py" "$here/peer/pile.py" data "$nb" $d $rho "$work/pile$nb.data" || exit 1
    declare -A setup=()
    for code in $codes; do setup[$code]=$(setupCpu "$code" "$nb"); done
    echo "# set-up CPU [s] at $target grains (0-step runs): $(for c in $codes; do printf '%s %s  ' "$c" "${setup[$c]}"; done)" | tee -a "$out"
    for rep in $(seq 1 "$reps"); do
        for code in $codes; do
            line=$(run "$code" "$nb" "$rep" "${setup[$code]}")
            echo "$line" | tee -a "$out"
        done
    done
done

# --- summary: the fastest repetition of each (code, size) ---------------------
"$py" - "$out" <<'EOF' | tee -a "$out"
import sys
best = {}
for line in open(sys.argv[1]):
    w = line.split()
    if not w or w[0].startswith("#") or "FAILED" in line:
        continue
    key = (w[0], int(w[1]))
    if key not in best or float(w[6]) > float(best[key][6]):
        best[key] = w
print("# summary (fastest repetition by wall-clock loop time): code grains particle-steps/s peakRSS[MiB] maxDisp/d KE[J] load1 cpu% | best particle-steps/CPU-s")
bestc = {}
for line in open(sys.argv[1]):
    w = line.split()
    if not w or w[0].startswith("#") or "FAILED" in line or len(w) < 15:
        continue
    key = (w[0], int(w[1]))
    bestc[key] = max(bestc.get(key, 0.0), float(w[14]))
for n in sorted({k[1] for k in best}):
    row = {c: best[(c, n)] for c in ("dda", "lammps", "liggghts", "lean") if (c, n) in best}
    for c, w in row.items():
        print(f"# {c:8s} {n:6d} {float(w[6]):10.3e} {float(w[7]):7.1f} {w[8]:>12s} {w[9]:>12s} {w[10]}/{w[11]} {w[12]:>3s} | {bestc.get((c, n), 0.0):10.3e}")
    peers = [float(row[c][6]) for c in ("lammps", "liggghts") if c in row]
    if "dda" in row and peers:
        pc = [bestc.get((c, n), 0.0) for c in ("lammps", "liggghts") if c in row]
        print(f"#   dda / faster peer = {float(row['dda'][6])/max(peers):.2f} wall-clock, {bestc.get(('dda', n), 0.0)/max(pc):.2f} CPU time (goal >= 2)")
    if "lean" in row and peers:
        pc = [bestc.get((c, n), 0.0) for c in ("lammps", "liggghts") if c in row]
        print(f"#   lean prototype / faster peer = {float(row['lean'][6])/max(peers):.2f} wall-clock, {bestc.get(('lean', n), 0.0)/max(pc):.2f} CPU time")
EOF
echo "peerComparison: results in $out"
