#!/bin/bash
#------------------------------------------------------------------------------
# The run time of each tutorial (README.md's tutorial table), measured in the
# same run as the check that it writes every result file README names
# (tests/common/readmeResults.py). The tutorials run one at a time, each from
# ./Allclean, in a scratch copy of tutorials/ (the dune tutorial rewrites its
# own dictionaries while it runs; the copy keeps the checkout as committed).
#
#   tests/benchmarks/tutorialTimes.sh [-o DIR] [tutorial ...]
#     tutorial  e.g. tutorials/channel/flatBed (default: every row of the table)
#     -o DIR    the scratch copy (default: a new /tmp/ddafoam-tutorialTimes.*),
#               kept afterwards so the plots can be looked at
# Prints per tutorial: wall-clock and CPU seconds (user + system of Allrun and
# everything it ran), the machine's 1-minute load average (lowest - highest of
# samples every 5 s during the run) and the PASS/FAIL line of the file check;
# appends the same to results/tutorialTimes-<host>.txt. A benchmark, not a test.
#------------------------------------------------------------------------------
self=$(readlink -f "$0")
cd "${0%/*}/../.." || exit 1
root=$PWD
: "${DDAFOAM_PROJECT_DIR:?source etc/bashrc first}"
py=${DDAFOAM_PYTHON:-/usr/bin/python3}

scratch=
while [ $# -gt 0 ]; do
    case "$1" in
    -o) scratch=$2; shift 2 ;;
    -h|-help) sed -n '3,/^#-----/p' "$self"; exit 0 ;;
    *) break ;;
    esac
done
tutorials=("$@")
if [ ${#tutorials[@]} -eq 0 ]; then
    mapfile -t tutorials < <(grep -o '^| `tutorials/[^`]*`' README.md | tr -d '|` ')
fi
[ -n "$scratch" ] || scratch=$(mktemp -d /tmp/ddafoam-tutorialTimes.XXXXXX)
mkdir -p "$scratch"
[ -d "$scratch/tutorials" ] || cp -r tutorials "$scratch/" || exit 1

out="$root/tests/benchmarks/results/tutorialTimes-$(hostname -s).txt"
{
    echo "# $(date -u '+%Y-%m-%d %H:%M UTC') $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
    echo "# tutorial wall_s cpu_s load1_min load1_max check"
} | tee -a "$out"

rc=0
for t in "${tutorials[@]}"; do
    c="$scratch/$t"
    [ -x "$c/Allrun" ] || { echo "$t: no Allrun in $c"; rc=1; continue; }
    ( cd "$c" && ./Allclean >/dev/null 2>&1 )
    loads="$scratch/loads.$$"
    ( while :; do cut -d' ' -f1 /proc/loadavg; sleep 5; done ) >"$loads" &
    sampler=$!
    /usr/bin/time -f '%e %U %S' -o "$scratch/time.$$" \
        sh -c 'cd "$1" && ./Allrun' sh "$c" >"$c/log.Allrun" 2>&1
    runRc=$?
    cut -d' ' -f1 /proc/loadavg >>"$loads"
    kill "$sampler"; wait "$sampler" 2>/dev/null
    read -r wall user sys <"$scratch/time.$$"
    range=$(sort -g "$loads" | sed -n '1p;$p' | paste -sd' ')
    if [ $runRc -eq 0 ]; then
        check=$("$py" "$root/tests/common/readmeResults.py" "$c" "$t") || rc=1
    else
        check="FAIL Allrun exit $runRc (see $c/log.Allrun)"; rc=1
    fi
    printf '%s %s %.1f %s %s\n' "$t" "$wall" "$(echo "$user + $sys" | bc -l)" "$range" "$check" | tee -a "$out"
    rm -f "$loads" "$scratch/time.$$"
done
echo "# cases in $scratch" | tee -a "$out"
exit $rc
