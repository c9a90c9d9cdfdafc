#!/bin/bash
#------------------------------------------------------------------------------
# The cost of the flow-grain coupling of ddaPisoFoam against the plain PISO
# step, on the dune tutorial (tutorials/channel/dune: kOmegaSST, 4500 cells,
# 411 discs of which 350 free, explicit DDA, moveBed).
#   tests/benchmarks/couplingCost.sh [-spinUp T] [-window T] [-np N] [-before DIR]
# One serial fluid-only spin-up to T (default 1.5 s, the tutorial's), then
# from it the same coupled window (default 0.1 s = 125 fluid steps) with
#   moveBed yes | moveBed no (static mesh) | couple off (pisoFoam),
# each serial and on N ranks (default 2). Per fluid step, from the columns
# of postProcessing/ddaCoupling/<T>/coupling.dat (means over the window
# without its first step): flow_s (PISO + turbulence + output), shear_s
# (bed shear), mapping_s (exposure, mapping, reduction over the ranks),
# dda_s (the sub-steps), mesh_s (moveBed: displacement, motion solve,
# quality check, mesh motion); for every run the solver's ExecutionTime
# and ClockTime per step (their increase over the window) and its
# end-of-run summary. Output: results/couplingCost-<host>.txt.
# -before DIR: also the build of the checkout DIR (its platforms/, e.g. the
# main branch's), each variant run with it and then with this build, back
# to back, so that both see the same load; rows "<variant>@before" and
# "<variant>@after" (the spin-up, fluid only, runs with this build).
# Not a test: nothing is asserted; run it on a quiet machine.
#------------------------------------------------------------------------------
here="$(cd "${0%/*}" && pwd)"
: "${DDAFOAM_PROJECT_DIR:?source etc/bashrc first}"
py="${DDAFOAM_PYTHON:-python3}"
spin=1.5 window=0.1 np=2 before=
while [ $# -gt 0 ]; do
    case "$1" in
    -spinUp) spin=$2; shift 2 ;;
    -window) window=$2; shift 2 ;;
    -np) np=$2; shift 2 ;;
    -before) before=$(cd "$2" && pwd) || exit 2; shift 2 ;;
    -h|-help) sed -n '2,24p' "$0"; exit 0 ;;
    *) echo "couplingCost.sh: unknown option $1" 1>&2; exit 2 ;;
    esac
done
out="$here/results/couplingCost-$(hostname).txt"
work=$(mktemp -d /tmp/ddafoam-couplingCost.XXXXXX)
trap 'rm -rf "$work"' EXIT
end=$("$py" -c "print(round($spin + $window, 9))")
# a snapshot of the binaries, so that a rebuild during the runs changes nothing
mkdir -p "$work/bin"
cp "$FOAM_USER_APPBIN/ddaPisoFoam" "$FOAM_USER_APPBIN/createLandform" "$FOAM_USER_LIBBIN"/libddaFoam*.so "$work/bin/" \
    || { echo "couplingCost.sh: build first (./Allwmake)"; exit 1; }
builds=(after)
if [ -n "$before" ]; then
    platform="$before/platforms/$(basename "$(dirname "$FOAM_USER_APPBIN")")"
    mkdir -p "$work/bin-before"
    cp "$platform/bin/ddaPisoFoam" "$platform"/lib/libddaFoam*.so "$work/bin-before/" \
        || { echo "couplingCost.sh: no build in $platform"; exit 1; }
    builds=(before after)
fi
export PATH="$work/bin:$PATH" LD_LIBRARY_PATH="$work/bin:$LD_LIBRARY_PATH"

# --- the spun-up case ----------------------------------------------------------
base="$work/base"
cp -r "$DDAFOAM_PROJECT_DIR/tutorials/channel/dune" "$base" || exit 1
(
    cd "$base" || exit 1
    . "$WM_PROJECT_DIR/bin/tools/RunFunctions"
    ./Allclean >/dev/null
    sed -i "s/^\( *couple  *\)[a-z]*;/\1off;/" constant/ddaProperties
    sed -i "s/^endTime .*/endTime $spin;/; s/^writeInterval .*/writeInterval $spin;/" system/controlDict
    restore0Dir >/dev/null
    runApplication createLandform >/dev/null
    runApplication "$py" landformChannel.py . >/dev/null
    runApplication blockMesh >/dev/null
    runApplication ddaPisoFoam >/dev/null || exit 1
    sed -i "s/^endTime .*/endTime $end;/; s/^writeInterval .*/writeInterval $window;/" system/controlDict
) || { echo "couplingCost.sh: the spin-up failed"; tail -n 20 "$base"/log.*; exit 1; }

# --- the variants ----------------------------------------------------------------
variant()   # name ranks build: a copy of the spun-up case set up as the name says
{
    local c="$work/$1@$3-$2"
    local bin="$work/bin"
    [ "$3" = before ] && bin="$work/bin-before"
    cp -r "$base" "$c"
    rm -f "$c"/log.*
    case "$1" in
    moveBed) sed -i "s/^\( *couple  *\)[a-z]*;/\1on;/" "$c/constant/ddaProperties" ;;
    static)  sed -i "s/^\( *couple  *\)[a-z]*;/\1on;/; s/^\( *moveBed  *\)[a-z]*;/\1no;/" "$c/constant/ddaProperties"
             rm "$c/constant/dynamicMeshDict" ;;
    off)     rm "$c/constant/dynamicMeshDict" ;;
    esac
    (
        cd "$c" || exit 1
        export PATH="$bin:$PATH" LD_LIBRARY_PATH="$bin:$LD_LIBRARY_PATH"
        if [ "$2" -gt 1 ]; then
            decomposePar -latestTime >log.decomposePar 2>&1 || exit 1
            mpirun --oversubscribe -x PATH -x LD_LIBRARY_PATH -np "$2" ddaPisoFoam -parallel >log.ddaPisoFoam 2>&1
        else
            ddaPisoFoam >log.ddaPisoFoam 2>&1
        fi
    ) || { echo "couplingCost.sh: $1 on $2 ranks failed"; tail -n 20 "$c/log.ddaPisoFoam"; exit 1; }
}

{
    echo "# couplingCost.sh -spinUp $spin -window $window -np $np${before:+ -before $before}"
    [ -n "$before" ] && echo "# before: $(git -C "$before" log -1 --format='%h %s' 2>/dev/null | cut -c1-90)"
    echo "# after: $(git -C "$DDAFOAM_PROJECT_DIR" log -1 --format='%h %s' 2>/dev/null | cut -c1-90)"
    echo "# $(date -u '+%Y-%m-%d %H:%M UTC'), $(hostname), $(nproc) CPUs: $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
    echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$out"
runs=()
for v in moveBed static off; do
    for r in 1 "$np"; do
        for b in "${builds[@]}"; do
            echo "couplingCost.sh: $v on $r rank(s), build $b"
            variant "$v" "$r" "$b" || exit 1
            runs+=("$v@$b-$r")
        done
    done
done
echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out"
"$py" - "$work" "$spin" "${runs[@]}" <<'EOF' | tee -a "$out"
import os
import re
import sys

work, spin, runs = sys.argv[1], sys.argv[2], sys.argv[3:]
print("# per fluid step [ms], means over the window less its first step; coupling = shear + mapping + dda + mesh;")
print("# exec/clock: the solver's ExecutionTime (CPU of the master) / ClockTime increase per step")
print("%-14s %5s %5s %8s %8s %8s %8s %8s %8s %8s %8s %8s %8s %9s" % (
    "run", "ranks", "steps", "substep", "flow", "shear", "mapping", "dda", "mesh", "coupling", "cpl/flow",
    "exec", "clock", "maxDisp/d"))
for run in runs:
    name, ranks = run.rsplit("-", 1)
    case = os.path.join(work, run)
    log = open(os.path.join(case, "log.ddaPisoFoam")).read()
    times = [(float(a), float(b)) for a, b in re.findall(r"ExecutionTime = ([0-9.e+-]+) s  ClockTime = ([0-9.e+-]+) s", log)]
    n = len(times)
    execMs = 1e3 * (times[-1][0] - times[0][0]) / (n - 1)
    clockMs = 1e3 * (times[-1][1] - times[0][1]) / (n - 1)
    dat = os.path.join(case, "postProcessing", "ddaCoupling", spin, "coupling.dat")
    if os.path.isfile(dat):
        rows = [[float(v) for v in l.split()] for l in open(dat) if not l.startswith("#")][1:]
        m = len(rows)
        mean = lambda k: sum(r[k] for r in rows) / m if len(rows[0]) > k else float("nan")
        flow, shear, mapping, dda, mesh = (1e3 * mean(k) for k in (8, 9, 10, 11, 12))
        coupling = shear + mapping + dda + (0 if mesh != mesh else mesh)
        print("%-14s %5s %5d %8.1f %8.2f %8.3f %8.3f %8.3f %8.3f %8.3f %8.3f %8.1f %8.1f %9.3g" % (
            name, ranks, n, mean(1), flow, shear, mapping, dda, mesh, coupling, coupling / flow, execMs, clockMs,
            rows[-1][7] / 1e-3))
    else:
        print("%-14s %5s %5d %8s %8s %8s %8s %8s %8s %8s %8s %8.1f %8.1f %9s" % (
            name, ranks, n, "-", "-", "-", "-", "-", "-", "-", "-", execMs, clockMs, "-"))
EOF
for r in "${runs[@]}"; do
    case "$r" in off@*) continue ;; esac
    echo "# end-of-run summary, $r:" >> "$out"
    sed -n '/mean wall-clock per fluid step/,/coupling\/flow/p' "$work/$r/log.ddaPisoFoam" | sed 's/^/#   /' >> "$out"
done
echo "couplingCost.sh: wrote $out"
