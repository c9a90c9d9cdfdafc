#!/bin/bash
#------------------------------------------------------------------------------
# Builds the LAMMPS of the threaded peer row of tests/benchmarks/peerComparison.sh
# (lammpsOmp, lammpsOmp1): Debian's own LAMMPS source (20220106, the version of
# /usr/bin/lmp) with the OPENMP package that Debian's binary lacks, and nothing
# else the comparison does not need. Outside the checkout; does nothing when the
# binary already exists.
#
#   tests/benchmarks/peer/buildLammpsOmp.sh [-v debian|native] [-j 2] [-p]
#     -v  flags variant (default debian):
#           debian  Debian's dpkg-buildflags for the package (debian/rules: a CMake
#                   build with CMAKE_BUILD_TYPE=None and these flags), without -g:
#                   -O2 -fstack-protector-strong -Wformat -Werror=format-security
#                   -D_FORTIFY_SOURCE=2; the peer's configuration as Debian ships it
#           native  -O3 -march=native (what a user tuning LAMMPS for this machine
#                   would try)
#     -j  compile jobs (default 2), run under nice -n 15
#     -p  print the binary's path (empty and status 1 when it is not built) and exit
#
# Binary: ${LAMMPS_OMP_DIR:-~/.cache/lammps-omp}/<variant>/lmp.
# Source: the Debian source package in ${LAMMPS_SRC_DIR:-~/.cache/lammps-src}
# (lammps_20220106.git7586adbb6a+ds1.orig.tar.xz); fetched there with
# `apt-get source --download-only lammps` when the folder holds none (needs a
# deb-src line). Debian's patches touch the docs, potentials path and spglib
# only, none of the code built here, so they are not applied.
# Packages: GRANULAR (pair gran/hooke/history, fix wall/gran) and OPENMP (its
# gran/hooke/history/omp, fix nve/sphere/omp, neighbour lists /omp); the OPT
# package has no granular style in this version, so it is left out. No MPI
# (BUILD_MPI=off: the serial STUBS library, as the rows run one process), OpenMP
# on, no JPEG/PNG/FFmpeg/gzip, compiler cache ccache.
# A benchmark dependency: never needed by tests/Alltest or CI.
#------------------------------------------------------------------------------
variant=debian jobs=2 printOnly=0
while getopts "v:j:ph" opt; do
    case "$opt" in
    v) variant=$OPTARG ;;
    j) jobs=$OPTARG ;;
    p) printOnly=1 ;;
    h) sed -n '3,/^#-----/p' "$0"; exit 0 ;;
    *) exit 2 ;;
    esac
done
case "$variant" in
debian) flags="-O2 -fstack-protector-strong -Wformat -Werror=format-security -Wdate-time -D_FORTIFY_SOURCE=2" ;;
native) flags="-O3 -march=native" ;;
*) echo "buildLammpsOmp: unknown variant '$variant' (debian or native)" 1>&2; exit 2 ;;
esac

top=${LAMMPS_OMP_DIR:-$HOME/.cache/lammps-omp}
srcPkg=${LAMMPS_SRC_DIR:-$HOME/.cache/lammps-src}
dir=$top/$variant
exe=$dir/lmp

if [ "$printOnly" = 1 ]; then
    [ -x "$exe" ] && { echo "$exe"; exit 0; }
    exit 1
fi
if [ -x "$exe" ]; then
    echo "buildLammpsOmp: $exe exists, nothing to do"
    exit 0
fi

for t in cmake c++ tar; do
    command -v "$t" >/dev/null || { echo "buildLammpsOmp: $t is missing" 1>&2; exit 1; }
done

# --- source ------------------------------------------------------------------
tarball=$(ls "$srcPkg"/lammps_*.orig.tar.* 2>/dev/null | head -1)
if [ -z "$tarball" ]; then
    mkdir -p "$srcPkg"
    echo "buildLammpsOmp: no source in $srcPkg, apt-get source --download-only lammps" 1>&2
    (cd "$srcPkg" && apt-get source --download-only lammps) >"$srcPkg/log.download" 2>&1
    tarball=$(ls "$srcPkg"/lammps_*.orig.tar.* 2>/dev/null | head -1)
    [ -n "$tarball" ] || { echo "buildLammpsOmp: could not fetch the source, see $srcPkg/log.download" 1>&2; exit 1; }
fi
src=$(ls -d "$top"/src/lammps-* 2>/dev/null | head -1)
if [ -z "$src" ] || [ ! -f "$src/cmake/CMakeLists.txt" ]; then
    mkdir -p "$top/src"
    tar -xf "$tarball" -C "$top/src" || { echo "buildLammpsOmp: cannot unpack $tarball" 1>&2; exit 1; }
    src=$(ls -d "$top"/src/lammps-* | head -1)
fi

# --- configure and build -----------------------------------------------------
build=$dir/build
mkdir -p "$build"
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
log=$dir/log.build
echo "buildLammpsOmp: building $exe ($flags, $jobs jobs, log $log)"
{
    cmake -S "$src/cmake" -B "$build" \
        -DCMAKE_BUILD_TYPE=None \
        -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
        -DBUILD_MPI=off -DBUILD_OMP=on -DBUILD_SHARED_LIBS=off \
        -DPKG_GRANULAR=on -DPKG_OPENMP=on \
        -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off -DWITH_GZIP=off \
        -DLAMMPS_MACHINE= "${launcher[@]}" \
    && nice -n 15 cmake --build "$build" -j "$jobs"
} >"$log" 2>&1 || { echo "buildLammpsOmp: build failed, see $log" 1>&2; exit 1; }

cp "$build/lmp" "$exe.tmp" && mv "$exe.tmp" "$exe" || { echo "buildLammpsOmp: no $build/lmp" 1>&2; exit 1; }
# the packages it holds, as a check that OPENMP and GRANULAR are in
echo "buildLammpsOmp: installed packages: $("$exe" -h | sed -n '/^Installed packages:/,/^List of/p' | sed -n '3p')"
echo "buildLammpsOmp: $exe"
