#!/bin/bash
# The heap of one rank of the wide periodic flat bed (makeCase.py) by holder,
# serially and on 2 ranks with discDecomposition replicated and shared:
#     [RUNS="serial replicated shared"] [OUT=dir] tests/sharedDiscs/massif.sh [N [LAYERS [ENDTIME]]]
# (default 1000 grains per row, 20 loose layers: 21,000 discs, 2 fluid steps
# of 5e-4 s). valgrind --tool=massif runs on rank 1 (the rank that does not
# write; the serial run's only rank), the other rank runs natively; the
# massif file and its ms_print at the peak go to OUT (default the work
# folder, kept with KEEP=1). Not a case test (it asserts nothing): a
# measurement.
. "${DDAFOAM_PROJECT_DIR:?source etc/bashrc first}/etc/RunFunctions"
testWork sharedDiscsMassif
py="${DDAFOAM_PYTHON:-python3}"
n=${1:-1000} layers=${2:-20} end=${3:-0.001}
out="${OUT:-$work}"
mkdir -p "$out" || exit 1
base="$work/base"
cp -r "$DDAFOAM_PROJECT_DIR/tutorials/channel/singleGrain" "$base"
"$py" "$here/../common/coupledCase.py" "$base" "$end" "$end" >/dev/null && "$py" "$here/makeCase.py" "$base" "$n" "$layers" shared 2 || exit 1
( cd "$base" && . "$WM_PROJECT_DIR/bin/tools/RunFunctions" && restore0Dir >/dev/null && blockMesh >log.blockMesh 2>&1 ) || exit 1
echo "load before: $(cut -d' ' -f1-3 /proc/loadavg); $(($(wc -l < "$base/constant/discs.csv") - 1)) discs"
massif="valgrind --tool=massif --depth=40 --threshold=0.1 --detailed-freq=4 --max-snapshots=200"
for c in ${RUNS:-serial replicated shared}; do
    cp -r "$base" "$work/$c"
    sed -i "s/discDecomposition shared;/discDecomposition ${c/serial/replicated};/" "$work/$c/constant/ddaProperties"
    (
        cd "$work/$c" || exit 1
        if [ "$c" = serial ]; then
            $massif --massif-out-file="$out/massif.$c" ddaPisoFoam >log.ddaPisoFoam 2>&1
        else
            decomposePar >log.decomposePar 2>&1 || exit 1
            mpirun --oversubscribe -np 2 sh -c "if [ \$OMPI_COMM_WORLD_RANK = 1 ]; then exec $massif --massif-out-file=$out/massif.$c ddaPisoFoam -parallel; else exec ddaPisoFoam -parallel; fi" \
                >log.ddaPisoFoam 2>&1
        fi
    ) || { echo "$c failed"; tail -n 20 "$work/$c/log.ddaPisoFoam"; exit 1; }
    ms_print --threshold=0.5 "$out/massif.$c" > "$out/massif.$c.txt"
    awk '/mem_heap_B=/ {split($0, a, "="); if (a[2] > m) m = a[2]} END {printf "%s rank 1: heap peak %.1f MiB\n", c, m/1048576}' c="$c" "$out/massif.$c"
    grep -h "discDecomposition: rank .* holds" "$work/$c/log.ddaPisoFoam" | sed "s/^ */    /"
done
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
