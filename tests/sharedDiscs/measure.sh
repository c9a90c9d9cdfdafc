#!/bin/bash
# Memory and DDA time per rank of a wide periodic flat bed (makeCase.py),
# serially and on 2 ranks with discDecomposition replicated and shared:
#     [RUNS="serial replicated shared"] tests/sharedDiscs/measure.sh [N [LAYERS [ENDTIME [CELLS [LID]]]]]
# (default 1000 grains per row, 20 loose layers: 21,000 discs, 10 fluid steps
# of 5e-4 s, 2 cells per mm along x, the lid at LID = 1 times its speed of
# tests/common/coupledCase.py, 4 times singleGrain's threshold; LID 3 puts a
# bed in transport). Prints per run and rank the peak RSS
# (/usr/bin/time -v), the CPU seconds of the DDA (serial and replicated: the
# summary's 'discs'; shared: each rank's sub-steps, exchanges (of which
# waits), splits, merges), the master's wall-clock per fluid step of the
# coupling (shear, exposure + mapping + reduction, DDA) and the wall time.
# Not a case test (it asserts nothing): a measurement.
. "${DDAFOAM_PROJECT_DIR:?source etc/bashrc first}/etc/RunFunctions"
testWork sharedDiscsMeasure
py="${DDAFOAM_PYTHON:-python3}"
n=${1:-1000} layers=${2:-20} end=${3:-0.005} cells=${4:-2} lid=${5:-1}
base="$work/base"
cp -r "$DDAFOAM_PROJECT_DIR/tutorials/channel/singleGrain" "$base"
"$py" "$here/../common/coupledCase.py" "$base" "$end" "$end" && "$py" "$here/makeCase.py" "$base" "$n" "$layers" shared "$cells" || exit 1
"$py" - "$base/0.orig/U" "$lid" <<'EOF' || exit 1
import re, sys
text = open(sys.argv[1]).read()
text, k = re.subn(r"(lid \{ type fixedValue; value uniform \()([^ ]+)",
                  lambda m: f"{m.group(1)}{float(m.group(2)) * float(sys.argv[2]):.10g}", text)
assert k == 1
open(sys.argv[1], "w").write(text)
EOF
( cd "$base" && . "$WM_PROJECT_DIR/bin/tools/RunFunctions" && restore0Dir >/dev/null && blockMesh >log.blockMesh 2>&1 ) || exit 1
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg); $(($(wc -l < "$base/constant/discs.csv") - 1)) discs"
for c in ${RUNS:-serial replicated shared}; do
    cp -r "$base" "$work/$c"
    sed -i "s/discDecomposition shared;/discDecomposition $c;/; s/discDecomposition serial;/discDecomposition replicated;/" \
        "$work/$c/constant/ddaProperties"
    (
        cd "$work/$c" || exit 1
        if [ "$c" = serial ]; then
            /usr/bin/time -v -o rss.0 ddaPisoFoam >log.ddaPisoFoam 2>&1
        else
            decomposePar >log.decomposePar 2>&1 || exit 1
            mpirun --oversubscribe -np 2 sh -c 'exec /usr/bin/time -v -o rss.$OMPI_COMM_WORLD_RANK ddaPisoFoam -parallel' \
                >log.ddaPisoFoam 2>&1
        fi
    ) || { echo "$c failed"; tail -n 20 "$work/$c/log.ddaPisoFoam"; exit 1; }
    for r in "$work/$c"/rss.*; do
        echo "$c rank ${r##*.}: peak RSS $(awk '/Maximum resident/ {printf "%.1f MiB", $6/1024}' "$r")," \
             "CPU $(awk '/User time/ {u=$4} /System time/ {s=$4} END {print u+s}' "$r") s," \
             "wall $(awk '/Elapsed/ {print $8}' "$r")"
    done
    grep -h -E "CPU .* discs|ddaPisoFoam: .*CPU s:|resident memory at the end|discDecomposition: rank .*(holds|at most)|^ *coupling .* ms: shear" "$work/$c/log.ddaPisoFoam" | sed "s/^ */    /"
    awk '/^DDA: .* in flight$/ {n++; g = $(NF-5); if ($(NF-2) > m) m = $(NF-2)} END {print "    " n " fluid steps, at most " m+0 " grains in flight, " g " grains loaded at the last"}' \
        "$work/$c/log.ddaPisoFoam"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
