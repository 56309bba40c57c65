#!/usr/bin/env bash
# run.sh [SECONDS] - run each libFuzzer target for SECONDS (default 60) with
# a fixed seed, from its seed corpus; exit 1 when any of them finds a crash,
# a leak, a hang or undefined behaviour (docs/fuzzing.md).
#
# Run it from the source tree after building the preset fuzz:
#     cmake --preset fuzz && cmake --build --preset fuzz -j2
#     tests/fuzz/run.sh 60
# RAST_FUZZ_BUILD names another build folder (default build/fuzz).
#
# Each target starts from a fresh corpus in BUILD/fuzz-run/TARGET/, seeded
# with the shipped scenes, the bad-input scenes, the OBJ model and the
# saved inputs of tests/fuzz/regress/TARGET/. What it finds is left in
# BUILD/fuzz-run/artifacts/ and printed in base64, so that a CI log alone is
# enough to add the input to tests/fuzz/regress/TARGET/.
set -uo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
seconds=${1:-60}
build=${RAST_FUZZ_BUILD:-build/fuzz}
if [ ! -x "$build/bin/fuzz_png" ]; then
    echo "run.sh: no fuzz targets in $build/bin: build the preset fuzz first" >&2
    exit 2
fi
bin=$(cd "$build/bin" && pwd)
run="$(cd "$build" && pwd)/fuzz-run"
rm -rf "$run"
mkdir -p "$run/artifacts"

# The scene target reads includes and OBJ files relative to its working
# folder: give it the parts the seeds include and the small OBJ model.
mkdir -p "$run/scene/work/parts" "$run/scene/work/models" "$run/scene/seeds"
cp scenes/parts/*.scene tests/cli/bad/parts/* "$run/scene/work/parts/"
cp scenes/models/house.obj "$run/scene/work/models/"
cp scenes/*.scene tests/cli/bad/*.scene tests/fuzz/regress/scene/* "$run/scene/seeds/"
mkdir -p "$run/obj/seeds" "$run/png/seeds"
cp scenes/models/house.obj tests/cli/bad/parts/*.obj tests/fuzz/regress/obj/* "$run/obj/seeds/"
cp tests/fuzz/regress/png/* "$run/png/seeds/"

# A finding, printed so that it can be saved from the log alone.
report() { # TARGET
    for f in "$run"/artifacts/"$1"-*; do
        [ -e "$f" ] || continue
        echo "fuzz_$1 found $(basename "$f") ($(wc -c <"$f") bytes). To keep it, save it as"
        echo "tests/fuzz/regress/$1/NAME (base64 -d below), fix the reader, and check that"
        echo "ctest -R fuzz_regress_$1 passes; docs/fuzzing.md says more."
        echo "----- base64 of $(basename "$f") -----"
        head -c 65536 "$f" | base64
        echo "-----"
    done
}

failed=0
for target in scene obj png; do
    dict=()
    [ -f "tests/fuzz/$target.dict" ] && dict=("-dict=$PWD/tests/fuzz/$target.dict")
    mkdir -p "$run/$target/corpus" "$run/$target/work"
    echo "fuzz_$target: $seconds s"
    # The working folder is where a scene's includes resolve; standard
    # input is empty, since a scene may include /dev/stdin. New inputs go
    # to corpus/, the seeds are only read. A valid scene near the vertex
    # and index limits takes several seconds to build under the sanitizers
    # (and some 500 MB): -timeout leaves room for that on a busy machine.
    (cd "$run/$target/work" &&
        "$bin/fuzz_$target" -seed=1 -max_total_time="$seconds" -timeout=30 -rss_limit_mb=2048 \
            -print_final_stats=1 "${dict[@]}" -artifact_prefix="$run/artifacts/$target-" \
            "$run/$target/corpus" "$run/$target/seeds" </dev/null >"$run/$target/log" 2>&1)
    status=$?
    grep -E "^(stat::number_of_executed_units|stat::new_units_added|Done)" "$run/$target/log" ||
        true
    if [ "$status" -ne 0 ]; then
        failed=1
        echo "FAIL: fuzz_$target exited with $status; the end of its log:"
        tail -n 60 "$run/$target/log"
        report "$target"
    fi
done
exit $failed
