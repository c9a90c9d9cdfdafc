#!/bin/bash
#------------------------------------------------------------------------------
# The same resting hexagonal heap run by the DDA library (its benchmark loop and the
# ddaSolver application on a case folder), LAMMPS and LIGGGHTS in their fastest serial
# granular styles, one after the other, interleaved within every repetition; and the
# threaded row: LAMMPS with -sf omp on 2 threads beside ddaSolver on 2 threads.
#
#   tests/benchmarks/peerComparison.sh [-n "1000 5000 20000 200000"] [-s 5000] [-r 3]
#                                      [-1 100000] [-c 1] [-t 0,1] [-o FILE] [--codes="..."]
#                                      [--omp-build=debian|native]
#     -n  grain counts, separated by spaces or commas (-n 5050,20100); each rounded up to a
#         full triangular pile
#     -s  steps per run (the same for every code)
#     -r  repetitions of every run; the summary keeps the fastest (least disturbed by
#         other processes), the raw file keeps them all
#     -1  sizes at or above this run once (default 100000: the 200k row, ~15 min, once)
#     -c  the core to pin the serial runs to (taskset -c)
#     -t  the two cores of the threaded rows (taskset -c, default 0,1)
#     -o  raw results file (default tests/benchmarks/results/peerComparison-<host>.txt)
#     --omp-build  the LAMMPS of the lammpsOmp rows: the build of peer/buildLammpsOmp.sh
#         -v native (default: -O3 -march=native, the faster: 14 % less CPU than Debian's
#         flags on the 20,100-grain heap, docs/performance.md) or -v debian (Debian's flags,
#         -O2); the environment variable LAMMPS_OMP=/path/to/lmp overrides it
#     --codes  which to run, in this order within a repetition (default all but lean and
#         lammpsMpi2):
#         dda         the library's explicit integrator in src/dda/bench/peerComparisonBench
#         ddaSolver   the application on a case folder of the same scene (peer/pile.py case)
#         lammps      LAMMPS pair gran/hooke/history (its fastest granular style)
#         lammpsGran  LAMMPS pair granular (hooke, linear_history): the style of earlier tables
#         liggghts    LIGGGHTS pair gran model hooke/stiffness
#         lammpsOmp1  LAMMPS gran/hooke/history, one core, run by the LAMMPS with the OPENMP
#                     package (peer/buildLammpsOmp.sh: Debian's source, 20220106) without
#                     the suffix: the threaded row's own serial time
#         lammpsOmp   the same LAMMPS with -sf omp -pk omp 2 (gran/hooke/history/omp,
#                     nve/sphere/omp, OMP_NUM_THREADS=2) on the two cores of -t, OpenMP's
#                     default wait policy (a waiting thread spins before it sleeps)
#         lammpsOmpP  the same with OMP_WAIT_POLICY=passive (a waiting thread sleeps at
#                     once): slower on two free cores, far faster on a loaded machine,
#                     where a spinning thread takes the core its partner needs
#         ddaSolver2  ddaSolver on the same case with OMP_NUM_THREADS=2 on the cores of -t;
#                     its loop[s] column is the steps' CPU time summed over both threads,
#                     so compare the threaded rows by their whole-process wall clock
#         lammpsMpi2  LAMMPS gran/hooke/history on 2 MPI ranks (mpirun -np 2), two cores
#         lean        src/dda/bench/leanExplicitBench.cpp, a prototype, NOT the library
#
# Needs: cmake + a C++17 compiler + Eigen (the library), ddaSolver on PATH (source
# etc/bashrc) for the ddaSolver row, lmp and liggghts (Debian packages lammps and liggghts,
# installed here with apt-get when missing and the script runs as root), /usr/bin/time,
# taskset, and a python3 with nothing beyond the standard library (${DDAFOAM_PYTHON:-python3}).
# A benchmark, not a test: nothing here runs in tests/Alltest or CI.
#
# Fairness (see tests/benchmarks/README.md and docs/performance.md):
#   same grains (spheres, m = rho pi d^3/6, I = m d^2/10), same positions and ids,
#   same kn, kt, mu, the same absolute damping coefficient on every contact, no
#   tangential damping, same dt (a fixed fraction of the contact time), same
#   number of steps, velocity Verlet in all, neighbour skin = the library's
#   broad-phase margin (0.1 d) checked every step, no output inside the loop
#   (thermo only at the first and last step, final state written after the loop;
#   ddaSolver: one write time, the end, and its energy rows every energyInterval steps),
#   one MPI rank, one thread, pinned; the threaded rows (lammpsOmp*, ddaSolver2) two
#   threads of one process on the same two cores, and the thread count each code reports
#   is checked (a row whose log names another count is FAILED). Rate = grains x steps / time.
#   Trajectories: every row's final state is compared with the first repetition of the
#   reference row of its family (lammps for the LAMMPS rows, dda for ddaSolver, ddaSolver
#   for ddaSolver2): the largest distance of a grain from its place there, over d, after
#   the size's repetitions (a "# trajectories" line; ddaSolver2 must give 0, bit-identity).
#
# Times per run: the loop (the codes' "Loop time", wall clock; ddaSolver: the CPU time of its
# steps, summary.dat discCpu_s), the loop's CPU time (user + system of the process less that
# of a 0-step run of the same code and size), and the whole process (wall clock and user +
# system from /usr/bin/time: start-up, reading the scene, the loop, writing the final state),
# and the peak memory (maximum resident set size).
#------------------------------------------------------------------------------
. "$(dirname "$0")/common.sh" || exit 1

sizes="1000 5000 20000 200000" steps=5000 reps=3 onceFrom=100000 core=1 cores2=0,1 out=""
codes="dda ddaSolver lammps lammpsGran liggghts lammpsOmp1 lammpsOmp lammpsOmpP ddaSolver2"
ompBuild=native
bench_options "n:sizes s:steps r:reps 1:onceFrom c:core t:cores2 o:out codes:codes
               omp-build:ompBuild" "$@"
sizes=${sizes//,/ }
[ -n "$out" ] || bench_results peerComparison
mkdir -p "$(dirname "$out")"

# --- scene -------------------------------------------------------------------
d=0.01 rho=2650 kn=1e6 kt=1e6 mu=0.5 zeta=0.3
dtFraction=0.05   # dt = t_c/20, t_c = pi sqrt(m_eff/kn) of two free grains
bench_pile $kn $kt $mu $zeta $d $rho $dtFraction

# --- tools -------------------------------------------------------------------
for t in cmake taskset /usr/bin/time; do
    command -v "$t" >/dev/null || { echo "peerComparison: $t is missing" 1>&2; exit 1; }
done
has() { [[ " $codes " == *" $1 "* ]]; }
need() {   # need PROGRAM PACKAGE
    command -v "$1" >/dev/null && return 0
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        echo "peerComparison: $1 missing, apt-get install -y $2" 1>&2
        DEBIAN_FRONTEND=noninteractive apt-get install -y -q "$2" >/dev/null 2>&1
    fi
    command -v "$1" >/dev/null || { echo "peerComparison: $1 missing (apt-get install $2)" 1>&2; exit 1; }
}
{ has lammps || has lammpsGran || has lammpsMpi2; } && need lmp lammps
has lammpsMpi2 && need mpirun openmpi-bin
has liggghts && need liggghts liggghts
{ has ddaSolver || has ddaSolver2; } && { command -v ddaSolver >/dev/null || { echo "peerComparison: ddaSolver not on PATH (source etc/bashrc)" 1>&2; exit 1; }; }
lmpOmp=""
if has lammpsOmp || has lammpsOmpP || has lammpsOmp1; then
    lmpOmp=${LAMMPS_OMP:-$("$here/peer/buildLammpsOmp.sh" -p -v "$ompBuild")}
    [ -n "$lmpOmp" ] && [ -x "$lmpOmp" ] || {
        echo "peerComparison: no LAMMPS with OPENMP for lammpsOmp, lammpsOmpP, lammpsOmp1: build it with" \
             "tests/benchmarks/peer/buildLammpsOmp.sh -v $ompBuild (~20 min on 2 busy cores), set" \
             "LAMMPS_OMP, or leave them out with --codes=..." 1>&2; exit 1; }
    "$lmpOmp" -h 2>/dev/null | grep -q OPENMP || { echo "peerComparison: $lmpOmp has no OPENMP package" 1>&2; exit 1; }
fi

build=${DDA_BENCH_BUILD:-$root/build/bench}
if has dda || has lean; then
    mkdir -p "$build"
    { cmake -S "$root/src/dda" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDDA_BUILD_TESTS=OFF \
        && cmake --build "$build" --target peerComparisonBench leanExplicitBench -j "$(nproc)"; } >"$build/log.build" 2>&1 \
        || { echo "peerComparison: library build failed, see $build/log.build" 1>&2; exit 1; }
fi

bench_work peerComparison
export OMP_NUM_THREADS=1

load1() { cut -d' ' -f1 /proc/loadavg; }
endTime() { awk -v n="$1" -v dt="$DT" 'BEGIN { printf "%.17g", n*dt }'; }

# launch CODE NBASE STEPS LOG DUMP: one run under /usr/bin/time, pinned
launch() {
    local code=$1 nb=$2 nsteps=$3 log=$4 dump=$5 exe deck
    local -a extra=()
    case $code in
    dda|lean)
        exe=$build/peerComparisonBench
        [ "$code" = lean ] && exe=$build/leanExplicitBench
        /usr/bin/time -v -o "$log.time" taskset -c "$core" "$exe" \
            integrator=explicit nBase="$nb" steps="$nsteps" dt="$DT" d=$d rho=$rho \
            kn=$kn kt=$kt mu=$mu zeta=$zeta out="$dump" >"$log" 2>&1 ;;
    ddaSolver|ddaSolver2)
        # a fresh copy of the case: ddaSolver writes its time folder, VTK and postProcessing
        local c=$log.case threads=1 cpus=$core
        [ "$code" = ddaSolver2 ] && threads=2 cpus=$cores2
        rm -rf "$c"; cp -r "$work/case$nb" "$c"
        sed -i "s/^endTime .*/endTime $(endTime "$nsteps");/" "$c/system/controlDict"
        OMP_NUM_THREADS=$threads /usr/bin/time -v -o "$log.time" taskset -c "$cpus" \
            ddaSolver -case "$c" >"$log" 2>&1
        # the final state as "id x y vx vy omega" (ids from 1, as the peers')
        local last; last=$(cd "$c" && ls -d [0-9]* 2>/dev/null | sort -g | tail -1)
        awk -F, 'NR > 1 { printf "%d %s %s %s %s %s\n", $1 + 1, $2, $3, $5, $6, $7 }' \
            "$c/$last/discs.csv" >"$dump" 2>/dev/null
        # the steps' CPU time and count, in the peers' words
        awk -v n="$(( nb*(nb + 1)/2 ))" '!/^#/ && NF >= 10 {
            printf "Loop time of %s on 1 procs for %d steps with %d atoms\n", $10, $2, n }' \
            "$c/postProcessing/dda/0/summary.dat" >>"$log" 2>/dev/null
        rm -rf "$c" ;;
    lammps|lammpsGran|lammpsOmp|lammpsOmpP|lammpsOmp1|lammpsMpi2|liggghts)
        exe=lmp deck=$here/peer/in.lammps
        local -a pre=(taskset -c "$core") wait=()
        case $code in
        lammps) extra=(-var style hookeHistory) ;;
        lammpsGran) extra=(-var style granular) ;;
        lammpsOmp1) exe=$lmpOmp extra=(-var style hookeHistory) ;;
        lammpsOmp|lammpsOmpP) exe=$lmpOmp extra=(-var style hookeHistory -sf omp -pk omp 2)
            pre=(taskset -c "$cores2")
            [ "$code" = lammpsOmpP ] && wait=(OMP_WAIT_POLICY=passive) ;;
        lammpsMpi2) extra=(-var style hookeHistory)
            pre=(mpirun --allow-run-as-root -np 2 --bind-to core --cpu-set "$cores2" -x OMP_NUM_THREADS=1) ;;
        liggghts) exe=liggghts deck=$here/peer/in.liggghts ;;
        esac
        env OMP_NUM_THREADS="$(threadsWanted "$code")" "${wait[@]}" \
        /usr/bin/time -v -o "$log.time" "${pre[@]}" "$exe" -nocite -log none -in "$deck" \
            -var data "$work/pile$nb.data" -var dump "$dump" -var nsteps "$nsteps" -var dt "$DT" \
            -var skin "$SKIN" -var kn $kn -var kt $kt -var mu $mu \
            -var cfree "$CFREE" -var cbase "$CBASE" -var gamman "$GAMMAN" -var mbase "$MBASE" \
            "${extra[@]}" >"$log" 2>&1 ;;
    esac
}

# CPU seconds (user + system) of the process timed into FILE.time
cpuSeconds() {
    awk -F': ' '/User time \(seconds\)|System time \(seconds\)/ { s += $2 } END { printf "%.4f", s }' "$1"
}
# wall-clock seconds of the process timed into FILE.time (h:mm:ss or m:ss)
wallSeconds() {
    sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$1" \
        | awk -F: '{ s = 0; for (i = 1; i <= NF; i++) s = 60*s + $i; printf "%.3f", s }'
}

# setupCpu CODE NBASE: CPU seconds of a run of 0 steps (start-up, set-up, output, exit)
setupCpu() {
    local log=$work/$1-$2-setup.log
    launch "$1" "$2" 0 "$log" "$work/$1-$2-setup.final"
    cpuSeconds "$log.time"
}

# threadsSeen CODE LOG: the thread count the run's log reports (ddaSolver: "DDA: T
# thread(s) per process"; LAMMPS: "... MPI tasks x T OpenMP threads", "no" = 1); for
# lammpsOmp 0 unless the pair style LAMMPS built its list for is gran/hooke/history/omp
threadsSeen() {
    case $1 in
    ddaSolver*) sed -n 's/^DDA: \([0-9]*\) thread(s) per process.*/\1/p' "$2" | tail -1 ;;
    lammps*)
        if [[ $1 == lammpsOmp* ]] && [ "$1" != lammpsOmp1 ] && ! grep -q 'pair gran/hooke/history/omp' "$2"; then
            echo 0; return
        fi
        sed -n 's/.*CPU use with [0-9]* MPI tasks x \([0-9a-z]*\) OpenMP threads.*/\1/p' "$2" \
            | tail -1 | sed 's/^no$/1/' ;;
    esac
}
threadsWanted() { case $1 in lammpsOmp|lammpsOmpP|ddaSolver2) echo 2 ;; *) echo 1 ;; esac; }

# run CODE NBASE REP SETUPCPU -> one raw line
run() {
    local code=$1 nb=$2 rep=$3 setup=$4 log=$work/$1-$2-$3.log dump=$work/$1-$2-$3.final
    local l0 l1 rc
    l0=$(load1)
    launch "$code" "$nb" "$steps" "$log" "$dump"
    rc=$?
    l1=$(load1)
    local loop rss cpu cpus wall motion planar=""
    loop=$(sed -n 's/^Loop time of \([0-9.eE+-]*\) on [0-9]* procs.* for \([0-9]*\) steps with \([0-9]*\) atoms.*/\1 \2 \3/p' "$log" | tail -1)
    rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$log.time")
    cpu=$(sed -n 's/.*Percent of CPU this job got: *\([0-9]*\)%.*/\1/p' "$log.time")
    cpus=$(cpuSeconds "$log.time")
    wall=$(wallSeconds "$log.time")
    if [ $rc -ne 0 ] || [ -z "$loop" ] || [ ! -s "$dump" ]; then
        echo "$code $nb $rep FAILED rc=$rc load=$l0/$l1 (log follows)"; sed 's/^/#   /' "$log" | tail -20
        return
    fi
    local threads=""
    case $code in
    ddaSolver*|lammps*)
        threads=$(threadsSeen "$code" "$log")
        if [ "$threads" != "$(threadsWanted "$code")" ]; then
            echo "$code $nb $rep FAILED: ${threads:-no} thread(s) reported, $(threadsWanted "$code") wanted (log follows)"
            sed 's/^/#   /' "$log" | tail -20
            return
        fi
        threads=" threads=$threads" ;;
    esac
    motion=$("$py" "$here/peer/pile.py" analyse "$nb" $d $rho "$dump")
    case $code in
    lammps*|liggghts) planar=" neighbourBuilds=$(sed -n 's/^Neighbor list builds = *\([0-9]*\).*/\1/p' "$log" | tail -1)" ;;
    lean|dda) planar=" listBuilds=$(sed -n 's/^list builds \([0-9]*\).*/\1/p' "$log")" ;;
    esac
    if [ "$code" = liggghts ]; then
        # one layer of spheres: every z must still be exactly 0 (column 7 of the dump)
        planar="$planar zNonZero=$(awk '$1 ~ /^[0-9]+$/ && NF >= 7 && $7 != 0 {n++} END {print n+0}' "$dump")"
    fi
    planar="$planar$threads"
    set -- $loop
    awk -v c="$code" -v nb="$nb" -v r="$rep" -v t="$1" -v s="$2" -v n="$3" -v rss="$rss" \
        -v m="$motion" -v l0="$l0" -v l1="$l1" -v cpu="$cpu" -v cs="$cpus" -v c0="$setup" \
        -v w="$wall" -v p="$planar" 'BEGIN {
        split(m, mm, " ");
        lc = cs - c0; rc = lc > 0 ? n*s/lc : 0;
        printf "%-10s %6d %3d %6d %6d %10.4f %12.4e %9.1f %12s %12s %5s %5s %4s %10.4f %12.4e %9.3f %9.3f %12.4e %12.4e%s\n",
               c, n, r, nb, s, t, n*s/t, rss/1024, mm[1], mm[2], l0, l1, cpu, lc, rc,
               w, cs, n*s/w, n*s/cs, p }'
}

# trajectories NBASE REPS: a "# trajectories" line, every row's final states against the
# first repetition of its reference rows (maxErr/d of each repetition)
trajectories() {
    local nb=$1 reps=$2 code ref rep line="# trajectories at $(( $1*($1 + 1)/2 )) grains, maxErr/d per repetition:"
    for code in $codes; do
        for ref in $(refsOf "$code"); do
            has "$ref" && [ -s "$work/$ref-$nb-1.final" ] || continue
            [ "$code" = "$ref" ] && [ "$reps" -lt 2 ] && continue
            line="$line  $code/$ref"
            for rep in $(seq 1 "$reps"); do
                [ "$code" = "$ref" ] && [ "$rep" = 1 ] && continue
                if [ -s "$work/$code-$nb-$rep.final" ]; then
                    line="$line $("$py" "$here/peer/pile.py" compare "$nb" $d $rho \
                        "$work/$ref-$nb-1.final" "$work/$code-$nb-$rep.final" | cut -d' ' -f1)"
                else
                    line="$line -"
                fi
            done
        done
    done
    echo "$line"
}
refsOf() {
    case $1 in
    lammpsOmp|lammpsOmpP) echo lammpsOmp1 lammps ;;
    lammps*|liggghts) echo lammps ;;
    ddaSolver) echo dda ;;
    ddaSolver2) echo ddaSolver ;;
    dda) echo dda ;;
    esac
}

{
    echo "# peerComparison.sh, $(date -u '+%Y-%m-%d %H:%M UTC'), host $host"
    echo "# cpu: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc --all) cores; serial runs pinned to core $core (1 MPI rank, OMP_NUM_THREADS=1); lammpsOmp, lammpsOmpP, ddaSolver2: cores $cores2, 2 threads of one process (OMP_NUM_THREADS=2); lammpsMpi2: 2 MPI ranks bound to cores $cores2"
    echo "# library: $(git -C "$root" rev-parse --short HEAD 2>/dev/null) ($(git -C "$root" status --porcelain -- src applications | wc -l) changed/new files under src, applications), $(c++ --version | head -1), CMAKE_BUILD_TYPE=Release"
    echo "# lammps: $(lmp -h 2>/dev/null | sed -n 's/^Large-scale[^-]*- //p' | head -1) ($(dpkg-query -W -f '${Version}' lammps 2>/dev/null))"
    [ -n "$lmpOmp" ] && echo "# lammpsOmp, lammpsOmpP, lammpsOmp1: $lmpOmp ($("$lmpOmp" -h 2>/dev/null | sed -n 's/^Large-scale[^-]*- //p' | head -1); peer/buildLammpsOmp.sh -v $ompBuild: $(sed -n 's/^CMAKE_CXX_FLAGS:STRING=//p' "$(dirname "$lmpOmp")/build/CMakeCache.txt" 2>/dev/null)); threaded rows on cores $cores2"
    echo "# liggghts: $(dpkg-query -W -f '${Version}' liggghts 2>/dev/null)"
    echo "# OpenMP environment of the threaded rows: $(env | grep -E '^(OMP_|GOMP_)' | grep -v '^OMP_NUM_THREADS=' | tr '\n' ' ')(OMP_NUM_THREADS set per row)"
    echo "# memory: $(free -g | awk '/^Mem:/ { print $2 }') GiB; load average at the start: $(cut -d' ' -f1-3 /proc/loadavg)"
    echo "# scene: resting hexagonal pile (dda::makeHexPile), base row fixed, d=$d m rho=$rho kg/m^3 spheres, m=$MASS kg, g=9.81"
    echo "# law: kn=$kn kt=$kt N/m, mu=$mu, zeta=$zeta -> c=$CFREE (free-free) $CBASE (free-base) N s/m, no tangential damping (gran/hooke/history: gamma_n=$GAMMAN 1/s, base mass $MBASE kg)"
    echo "# dt=$DT s = $dtFraction t_c (t_c=$TC s); steps=$steps; skin=$SKIN m checked every step"
    echo "# columns: code grains rep nBase steps loop[s] particle-steps/s peakRSS[MiB] maxDisp/d KE[J] load1(before) load1(after) cpu%(whole process) loopCPU[s] particle-steps/loop-CPU-s process-wall[s] process-CPU[s] particle-steps/process-wall-s particle-steps/process-CPU-s"
    echo "# loopCPU = user+system CPU time of the run - that of a 0-step run of the same code and size (start-up, set-up, output); ddaSolver's loop[s] is the CPU time of its steps (summary.dat discCpu_s)"
} >"$out"

for target in $sizes; do
    bench_rows "$target"
    "$py" "$here/peer/pile.py" data "$nb" $d $rho "$work/pile$nb.data" || exit 1
    if has ddaSolver || has ddaSolver2; then
        "$py" "$here/peer/pile.py" case "$nb" $d $rho $kn $kt $mu $zeta "$DT" "$steps" "$work/case$nb" || exit 1
    fi
    declare -A setup=()
    for code in $codes; do setup[$code]=$(setupCpu "$code" "$nb"); done
    echo "# set-up CPU [s] at $target grains (0-step runs): $(for c in $codes; do printf '%s %s  ' "$c" "${setup[$c]}"; done)" | tee -a "$out"
    n=$reps; [ "$target" -ge "$onceFrom" ] && n=1
    for rep in $(seq 1 "$n"); do
        for code in $codes; do
            line=$(run "$code" "$nb" "$rep" "${setup[$code]}")
            echo "$line" | tee -a "$out"
        done
    done
    trajectories "$nb" "$n" | tee -a "$out"
done

# --- summary: the fastest repetition of each (code, size) ---------------------
"$py" - "$out" <<'EOF' | tee -a "$out"
import sys
rows = {}
for line in open(sys.argv[1]):
    w = line.split()
    if not w or w[0].startswith("#") or "FAILED" in line or len(w) < 19:
        continue
    rows.setdefault((w[0], int(w[1])), []).append(w)
order = ("dda", "ddaSolver", "lammps", "lammpsGran", "liggghts", "lammpsOmp1", "lammpsOmp",
         "lammpsOmpP", "ddaSolver2", "lammpsMpi2", "lean")
best = lambda k, col: max(float(w[col]) for w in rows[k])
q = lambda a, b: a/b if b else float("nan")
print("# summary, best repetition of each column: code grains | loop: particle-steps/s wall, /CPU-s"
      " | whole process: /wall-s, /CPU-s | peak RSS [MiB] | maxDisp/d KE[J] (first repetition)")
for n in sorted({k[1] for k in rows}):
    for c in order:
        if (c, n) not in rows:
            continue
        w0 = rows[(c, n)][0]
        print(f"# {c:10s} {n:7d} | {best((c, n), 6):10.3e} {best((c, n), 14):10.3e} | "
              f"{best((c, n), 17):10.3e} {best((c, n), 18):10.3e} | "
              f"{min(float(w[7]) for w in rows[(c, n)]):8.1f} | {w0[8]} {w0[9]}")
    for mine in ("ddaSolver", "dda"):
        if (mine, n) not in rows:
            continue
        for peer in ("lammps", "liggghts", "lammpsOmp1"):
            if (peer, n) in rows:
                print(f"#   {mine} / {peer} = {q(best((mine, n), 18), best((peer, n), 18)):.2f} whole process"
                      f" (CPU), {q(best((mine, n), 17), best((peer, n), 17)):.2f} whole process (wall),"
                      f" {q(best((mine, n), 14), best((peer, n), 14)):.2f} loop (CPU)")
    if ("ddaSolver", n) in rows and ("dda", n) in rows:
        print(f"#   ddaSolver's steps / the bench's loop = {q(best(('ddaSolver', n), 14), best(('dda', n), 14)):.3f} (loop CPU)")
    # the threaded rows: wall clock is what two threads buy; CPU is what they cost
    for a, b, what in (("ddaSolver2", "lammpsOmp", "2 threads against 2 threads"),
                       ("ddaSolver2", "lammpsOmpP", "2 threads against 2 passive threads"),
                       ("lammpsOmpP", "lammpsOmp1", "LAMMPS -sf omp 2 passive threads against its own serial"),
                       ("ddaSolver2", "lammpsMpi2", "2 threads against 2 MPI ranks"),
                       ("lammpsOmp", "lammpsOmp1", "LAMMPS -sf omp 2 threads against its own serial"),
                       ("ddaSolver2", "ddaSolver", "ddaSolver 2 threads against 1"),
                       ("lammpsOmp1", "lammps", "the OPENMP build's serial against Debian's lmp")):
        if (a, n) in rows and (b, n) in rows:
            loop = (f", {q(best((a, n), 6), best((b, n), 6)):.2f} loop (wall)"
                    if not a.startswith("ddaSolver") else "")
            print(f"#   {a} / {b} = {q(best((a, n), 17), best((b, n), 17)):.2f} whole process (wall),"
                  f" {q(best((a, n), 18), best((b, n), 18)):.2f} whole process (CPU){loop}: {what}")
EOF
echo "peerComparison: results in $out"
