#!/bin/bash
#------------------------------------------------------------------------------
# A resting heap of a million discs in ddaSolver: peak memory and rate, against the same
# heap at 20,000 discs (the scene of peerComparison.sh: d = 0.01 m, kn = kt = 1e6 N/m,
# mu 0.5, zeta 0.3, dt = t_c/20, base row fixed, no walls), and where the memory goes.
#
#   tests/benchmarks/millionDiscs.sh [-n "20000 1000000"] [-s 300] [-c 1] [-m] [-o FILE]
#     -n  grain counts (each rounded up to a full triangular pile)
#     -s  steps per run
#     -c  the core to pin to (taskset -c)
#     -m  also run the largest size under heaptrack (peak heap by allocation site)
#     -o  raw results file (default tests/benchmarks/results/millionDiscs-<host>.txt)
#
# Needs ddaSolver on PATH (source etc/bashrc), /usr/bin/time, taskset, python3; heaptrack
# and heaptrack_print for -m. A benchmark, not a test: nothing here runs in tests/Alltest.
# Each size runs once (the million takes minutes and ~1 GiB on a shared machine).
#------------------------------------------------------------------------------
. "$(dirname "$0")/common.sh" || exit 1

sizes="20000 1000000" steps=300 core=1 massif=false out=""
bench_options "n:sizes s:steps c:core m=massif o:out" "$@"
command -v ddaSolver >/dev/null || { echo "millionDiscs: ddaSolver not on PATH (source etc/bashrc)" 1>&2; exit 1; }
[ -n "$out" ] || bench_results millionDiscs
mkdir -p "$(dirname "$out")"

d=0.01 rho=2650 kn=1e6 kt=1e6 mu=0.5 zeta=0.3
bench_pile $kn $kt $mu $zeta $d $rho 0.05
bench_work millionDiscs
export OMP_NUM_THREADS=1

{
    echo "# millionDiscs.sh, $(date -u '+%Y-%m-%d %H:%M UTC'), host $host, $(git -C "$root" rev-parse --short HEAD) ($(git -C "$root" status --porcelain -- src applications | wc -l) changed files under src, applications)"
    bench_machine; echo "# pinned to core $core; memory $(free -g | awk '/^Mem:/ { print $2 }') GiB"
    echo "# scene: peerComparison.sh's heap, dt=$DT s, $steps steps; ddaSolver defaults (energyInterval, guard checkInterval)"
    echo "# columns: grains steps stepsCPU[s] disc-steps/CPU-s(free discs, summary.dat) process-wall[s] process-CPU[s] peakRSS[MiB] RSS/grain[B] load1(before) load1(after)"
} >"$out"

for target in $sizes; do
    bench_rows "$target"
    c=$work/case$nb
    "$py" "$here/peer/pile.py" case "$nb" $d $rho $kn $kt $mu $zeta "$DT" "$steps" "$c" || exit 1
    l0=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -v -o "$c/time" taskset -c "$core" ddaSolver -case "$c" >"$c/log" 2>&1
    rc=$?
    l1=$(cut -d' ' -f1 /proc/loadavg)
    if [ $rc -ne 0 ]; then
        echo "$n FAILED rc=$rc (log follows)" | tee -a "$out"; tail -20 "$c/log" | sed 's/^/#   /' | tee -a "$out"
        continue
    fi
    awk -v n="$n" -v l0="$l0" -v l1="$l1" -v tf="$c/time" '
        !/^#/ && NF >= 10 { steps = $2; rate = $9; cpu = $10 }
        END {
            while ((getline line < tf) > 0) {
                if (line ~ /Maximum resident set size/) { sub(/.*: /, "", line); rss = line }
                if (line ~ /User time|System time/) { sub(/.*: /, "", line); pcpu += line }
                if (line ~ /Elapsed \(wall clock\)/) { sub(/.*: /, "", line); k = split(line, p, ":");
                    w = 0; for (i = 1; i <= k; i++) w = 60*w + p[i] }
            }
            printf "%8d %5d %9.3f %12.4e %9.2f %9.2f %9.1f %7.0f %5s %5s\n",
                   n, steps, cpu, rate, w, pcpu, rss/1024, rss*1024/n, l0, l1 }' \
        "$c/postProcessing/dda/0/summary.dat" | tee -a "$out"
    grep -E "energy drift|largest overlap" "$c/log" | sed 's/^ */#     /' | tee -a "$out"
    largest=$c
done

if $massif && [ -n "$largest" ]; then
    command -v heaptrack >/dev/null || { echo "millionDiscs: heaptrack missing" 1>&2; exit 1; }
    rm -rf "$largest"/[0-9]* "$largest/postProcessing" "$largest/VTK"
    ( cd "$work" && taskset -c "$core" heaptrack -o "$work/heap" "$(command -v ddaSolver)" -case "$largest" >"$largest/log.heaptrack" 2>&1 )
    {
        echo "# heaptrack of the largest run: peak heap and the allocation sites that hold it"
        echo "# (size at the peak, then the allocating function: the first frame below the allocator)"
        heaptrack_print -f "$work"/heap.* --print-peaks 1 --print-allocators 0 --print-temporary 0 \
            --print-leaks 0 --peak-limit 14 2>/dev/null | "$py" -c '
import re, sys
lines = sys.stdin.read().split("\n")
lines = lines[next((i for i, l in enumerate(lines) if l.startswith("PEAK MEMORY")), len(lines)):]
generic = re.compile(r"^(std::|void std::|operator new|malloc|__gnu_cxx|Foam::List|Foam::UList)")
i = 0
while i < len(lines):
    m = re.match(r"^(\S+) peak memory consumed over (\d+) calls from", lines[i])
    i += 1
    if not m:
        continue
    frames = []
    while i < len(lines) and not re.match(r"^\S+ peak memory consumed", lines[i]):
        f = lines[i].strip()
        if f and not f.startswith(("at ", "in ")) and "consumed over" not in f:
            frames.append(f)
        i += 1
    own = [f for f in frames if not generic.match(f)]
    site = own[0] if own else (frames[0] if frames else "?")
    caller = own[1] if len(own) > 1 else ""
    print("#   %8s  %s  <-  %s" % (m.group(1), site[:90], caller[:70]))
' 
        heaptrack_print -f "$work"/heap.* 2>/dev/null | grep -E "^peak heap memory|^peak RSS|^total memory" | sed 's/^/# /'
    } | tee -a "$out"
fi
echo "millionDiscs: results in $out"
