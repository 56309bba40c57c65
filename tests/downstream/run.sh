#!/usr/bin/env bash
# run.sh - build and test the project of this folder against rast one way
# (tests/downstream/suite.cmake).
#
#   run.sh install RAST_BUILD PREFIX
#       install the build tree RAST_BUILD into PREFIX (emptied first)
#   run.sh package|pkgconfig PREFIX WORK [CMAKE-ARG...]
#       this project in WORK with rast from PREFIX: find_package(rast), or
#       pkg-config --cflags --libs rast
#   run.sh bench PREFIX WORK RAST_BUILD RAST_SOURCE
#       rast-bench with no SCENE runs the bench scenes installed in PREFIX;
#       copied with them to WORK/moved, the copy's own; the one of the build
#       tree RAST_BUILD, those of RAST_SOURCE (one short frame of each,
#       rast alone)
#   run.sh subdir RAST_SOURCE WORK [CMAKE-ARG...]
#       this project in WORK with add_subdirectory(RAST_SOURCE); when that
#       makes a shared librast, also check that it has a SONAME and exports
#       nothing but rast_* symbols
# Each way builds render_default and runs the project's tests.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
mode=$1 from=$2 work=$3
shift 3

if [ "$mode" = install ]; then
    rm -rf "$work"
    cmake --install "$from" --prefix "$work"
    exit 0
fi

# $1: the rast-bench to run; $2: the folder its scenes must come from.
bench_from() {
    local out
    out=$(env -u RAST_BENCH_SCENES "$1" --no-osmesa --frames 1 --warmup 0 --size 16x16) ||
        { echo "$out"; echo "FAIL: $1 with no SCENE failed"; exit 1; }
    grep -q "^$2/fill\.scene  16x16: " <<<"$out" ||
        { echo "$out"; echo "FAIL: $1 did not run $2/fill.scene"; exit 1; }
    echo "$1: ran $(grep -c '^/.*\.scene  16x16: ' <<<"$out") scenes of $2"
}
if [ "$mode" = bench ]; then
    build=$1 source=$2
    bench_from "$from/bin/rast-bench" "$from/share/rast/scenes/bench"
    rm -rf "$work"
    mkdir -p "$work/moved"
    cp -a "$from/bin" "$from/share" "$work/moved/"
    bench_from "$work/moved/bin/rast-bench" "$work/moved/share/rast/scenes/bench"
    bench_from "$build/bin/rast-bench" "$source/scenes/bench"
    exit 0
fi

rm -rf "$work"
case "$mode" in
package) set -- -DRAST_USE=package -DCMAKE_PREFIX_PATH="$from" "$@" ;;
pkgconfig)
    export PKG_CONFIG_PATH="$from/lib/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
    echo "pkg-config --cflags --libs rast: $(pkg-config --cflags --libs rast)"
    set -- -DRAST_USE=pkgconfig "$@" ;;
subdir) set -- -DRAST_USE=subdir -DRAST_SOURCE="$from" "$@" ;;
*) echo "run.sh: unknown way '$mode'" >&2; exit 2 ;;
esac
cmake -S "$here" -B "$work" "$@"
cmake --build "$work" -j2
ctest --test-dir "$work" --output-on-failure

lib=$(find "$work" -name 'librast.so.*.*' -print -quit)
if [ "$mode" = subdir ] && [ -n "$lib" ]; then
    soname=$(objdump -p "$lib" | awk '$1 == "SONAME" { print $2 }')
    [ "$soname" = librast.so.0 ] || { echo "FAIL: $lib has SONAME '$soname'"; exit 1; }
    others=$(nm -D --defined-only "$lib" | awk '{ print $3 }' | grep -v '^rast_' || true)
    [ -z "$others" ] || { echo "FAIL: $lib exports more than rast_*:"; echo "$others"; exit 1; }
    echo "$lib: SONAME $soname, $(nm -D --defined-only "$lib" | wc -l) symbols, all rast_*"
fi
