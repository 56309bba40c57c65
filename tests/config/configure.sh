#!/usr/bin/env bash
# configure.sh - configure the project in a build folder of its own and check
# what the configuration said and which tests it made.
#
#   configure.sh [--hide-osmesa] [--code N] [--says RE]... [--tests-have RE]...
#                [--tests-lack RE]... [--build] -- SOURCE BUILD [CMAKE-ARG...]
#
# --hide-osmesa  run pkg-config with a package folder holding every .pc file
#                of this machine except osmesa.pc, as on a machine without it
# --code N       cmake's exit code (default 0)
# --says RE      cmake's output (stdout and stderr) has a line matching RE
# --tests-have RE / --tests-lack RE
#                `ctest -N` in BUILD lists / does not list a test matching RE
# --build        then build BUILD and run its tests (all but the `config`
#                ones, which would configure again, and so on)
# Regular expressions are grep -E patterns.
set -u
code=0 hide=0 build=0 says=() have=() lack=()
while [ $# -gt 0 ]; do
    case "$1" in
    --hide-osmesa) hide=1; shift ;;
    --code) code=$2; shift 2 ;;
    --says) says+=("$2"); shift 2 ;;
    --tests-have) have+=("$2"); shift 2 ;;
    --tests-lack) lack+=("$2"); shift 2 ;;
    --build) build=1; shift ;;
    --) shift; break ;;
    *) echo "configure.sh: unknown option $1" >&2; exit 2 ;;
    esac
done
[ $# -ge 2 ] || { echo "configure.sh: needs SOURCE and BUILD" >&2; exit 2; }
src=$1 dir=$2
shift 2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
complain() { echo "FAIL: $*"; fail=1; }

if [ "$hide" -eq 1 ]; then
    mkdir "$tmp/pc"
    for d in $(pkg-config --variable pc_path pkg-config | tr ':' ' '); do
        for pc in "$d"/*.pc; do
            [ -e "$pc" ] || continue
            name=$(basename "$pc")
            [ "$name" = osmesa.pc ] || [ -e "$tmp/pc/$name" ] || ln -s "$pc" "$tmp/pc/$name"
        done
    done
    export PKG_CONFIG_LIBDIR=$tmp/pc PKG_CONFIG_PATH=
fi

# A fresh configuration each time: an earlier cache must not answer for it.
rm -f "$dir/CMakeCache.txt"
cmake -S "$src" -B "$dir" "$@" >"$tmp/out" 2>&1
rc=$?
[ "$rc" -eq "$code" ] || complain "cmake exited $rc, expected $code"
for re in "${says[@]}"; do
    grep -Eq -- "$re" "$tmp/out" || complain "cmake's output has no line matching /$re/"
done
if [ "$rc" -eq 0 ]; then
    ctest --test-dir "$dir" -N >"$tmp/tests" 2>&1 || complain "ctest -N failed"
    for re in "${have[@]}"; do
        grep -Eq -- "Test +#[0-9]+: ($re)" "$tmp/tests" || complain "no test matches /$re/"
    done
    for re in "${lack[@]}"; do
        grep -Eq -- "Test +#[0-9]+: ($re)" "$tmp/tests" && complain "a test matches /$re/"
    done
fi
if [ "$fail" -eq 0 ] && [ "$build" -eq 1 ]; then
    if ! cmake --build "$dir" -j2 >"$tmp/build" 2>&1; then
        complain "the build failed"
        tail -n 40 "$tmp/build"
    elif ! ctest --test-dir "$dir" -j2 -LE config --output-on-failure >"$tmp/ctest" 2>&1; then
        complain "its tests failed"
        tail -n 60 "$tmp/ctest"
    else
        tail -n 3 "$tmp/ctest"
    fi
fi
if [ "$fail" -ne 0 ]; then
    echo "--- cmake -S $src -B $dir $*"
    cat "$tmp/out"
    exit 1
fi
exit 0
