#!/usr/bin/env bash
# out_of_memory.sh RAST DIR WORKDIR - running out of memory, end to end.
#
# Under `ulimit -v` (400 MB of address space) the scene DIR/huge-sphere.scene
# cannot be read or drawn (an error located at its sphere either way) and
# DIR/huge-image.scene cannot get its framebuffer. Each must end in one clear
# error, exit 1, and leave an existing OUT.png as it was. A sanitizer build cannot even start under such a limit (ASan
# reserves terabytes of address space): then the test is skipped (exit 77);
# the scene reader's every allocation failure is tested in test_scene_errors.
set -u
rast=$1 dir=$2 work=$3
limit=400000
mkdir -p "$work"
if ! (ulimit -v $limit && "$rast" --version) >/dev/null 2>&1; then
    echo "SKIP: $rast cannot start under ulimit -v $limit (a sanitizer build)"
    exit 77
fi
fail=0
check() { # SCENE REGEX
    out="$work/oom-keep.png"
    printf 'an earlier picture\n' >"$out"
    (ulimit -v $limit && exec "$rast" render "$dir/$1" -o "$out") >"$work/oom.out" 2>"$work/oom.err"
    rc=$?
    if [ "$rc" -ne 1 ] || [ "$(wc -l <"$work/oom.err")" -ne 1 ] ||
        ! grep -Eq -- "$2" "$work/oom.err" || [ "$(cat "$out")" != "an earlier picture" ]; then
        echo "FAIL: $1: exit $rc, stderr:"; cat "$work/oom.err"; fail=1
    fi
}
check huge-sphere.scene '^.*huge-sphere\.scene:3:1: error: out of memory'
check huge-image.scene '^rast: error: out of memory for a 16384x16384 framebuffer$'
exit $fail
