# shellcheck shell=bash
#------------------------------------------------------------------------------
# The pieces every benchmark script of tests/benchmarks shares, sourced after
# the script's own comment block:
#     . "${0%/*}/common.sh"            # root, here, py, host, self; cd $root
#     bench_results scaling            # out=results/scaling-<host>.txt
#     bench_pile 1e6 1e6 0.5 0.3 0.01 2650 0.05   # the heap's DT, TC, ...
#     bench_build peerComparisonBench  # build=..., the targets built
#     bench_work ddaScaling            # work=a scratch folder, removed at exit
#     bench_help                       # -h: the script's comment block
#     bench_options "n:sizes p=profile" "$@"   # the script's options
#     bench_machine                    # '# cpu: ...' line of a results file
#     bench_rows 20000                 # nb, n: the smallest full heap of 20000 grains
# A benchmark is not a test: nothing here runs in tests/Alltest or CI.
#------------------------------------------------------------------------------
self=$(readlink -f "$0")
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
here=$root/tests/benchmarks
py=${DDAFOAM_PYTHON:-/usr/bin/python3}
host=$(hostname -s 2>/dev/null || echo machine)
cd "$root" || exit 1

# bench_help: prints the calling script's comment block (its usage)
bench_help() { sed -n '3,/^#-----/p' "$self"; }

# bench_options "SPEC ..." "$@": the script's options, each SPEC one of
#     x:var    -x ARG sets var=ARG
#     x=var    -x sets var=true
#     name:var --name=ARG sets var=ARG (a name of two or more letters)
# -h prints the usage (bench_help) and exits 0; an unknown option exits 2 (getopts names
# it; an unknown long one: "unknown --name")
bench_options() {
    local spec=$1 letters="" entry name opt
    shift
    for entry in $spec; do
        name=${entry%%[:=]*}
        if [ ${#name} -gt 1 ]; then
            case $letters in *-:*) ;; *) letters+="-:" ;; esac
        elif [ "${entry:1:1}" = : ]; then
            letters+="$name:"
        else
            letters+=$name
        fi
    done
    OPTIND=1
    while getopts "${letters}h" opt; do
        [ "$opt" = h ] && { bench_help; exit 0; }
        for entry in $spec; do
            name=${entry%%[:=]*}
            if [ "$opt" = - ] && [ ${#name} -gt 1 ] && [ "${OPTARG#"$name"=}" != "$OPTARG" ]; then
                printf -v "${entry#*:}" %s "${OPTARG#"$name"=}"
                continue 2
            elif [ "$opt" = "$name" ]; then
                if [ "${entry:1:1}" = : ]; then printf -v "${entry#*:}" %s "$OPTARG"
                else printf -v "${entry#*=}" %s true
                fi
                continue 2
            fi
        done
        [ "$opt" = - ] && echo "unknown --$OPTARG" 1>&2
        exit 2
    done
}

# bench_results NAME [DIR]: out=DIR/NAME-<host>.txt (DIR: results/), DIR made
bench_results() {
    local dir=${2:-$here/results}
    out=$dir/$1-$host.txt
    mkdir -p "$dir"
}

# bench_pile KN KT MU ZETA D RHO DTFRACTION: the resting hexagonal heap of
# peerComparison.sh, its step DT (DTFRACTION of the contact time TC) and the
# other numbers peer/pile.py prints, as shell variables
bench_pile() {
    eval "$("$py" "$here/peer/pile.py" params "$@")" || exit 1
}

# bench_build TARGET...: builds the library's benchmarks from ${DDA_SRC:-src/dda}
# into build=${DDA_BENCH_BUILD:-build/bench} with ${BENCH_JOBS:-2} jobs; stops
# with the log's name when the build fails
bench_build() {
    local src=${DDA_SRC:-$root/src/dda}
    build=${DDA_BENCH_BUILD:-$root/build/bench}
    mkdir -p "$build"
    { cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DDDA_BUILD_TESTS=OFF \
        && cmake --build "$build" --target "$@" -j "${BENCH_JOBS:-2}"; } >"$build/log.build" 2>&1 \
        || { echo "$(basename "$self" .sh): library build failed, see $build/log.build" 1>&2; exit 1; }
}

# bench_work PREFIX: work=a new /tmp/PREFIX.* folder, removed when the script ends
bench_work() {
    work=$(mktemp -d "/tmp/$1.XXXXXX")
    trap 'rm -rf "$work"' EXIT
}

# bench_machine: the processor, the core count and the load, for a results header
bench_machine() {
    echo "# cpu: $(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1), $(nproc --all) cores; load $(cut -d' ' -f1-3 /proc/loadavg)"
}

# bench_rows TARGET: nb = the rows of the smallest triangular heap with at least TARGET
# grains, n = its grains (nb (nb + 1)/2)
bench_rows() {
    nb=1
    while [ $((nb*(nb + 1)/2)) -lt "$1" ]; do nb=$((nb + 1)); done
    n=$((nb*(nb + 1)/2))
}
