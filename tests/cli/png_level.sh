#!/usr/bin/env bash
# png_level.sh PROGRAM WORKDIR [ARG...] - --png-level reaches the PNG writer:
# the same render written at levels 0, 1 and 9 (and with no --png-level) must
# give a stored file larger than level 1's, level 9's no larger than level
# 1's, and the default the very bytes of level 1. PROGRAM is `rast render` or
# rast-osmesa, called as PROGRAM ARG... -o OUT.
set -eu
work=$2
prog=$1
shift 2
out=$work/png-level
for level in 0 1 9; do
    "$prog" "$@" -o "$out-$level.png" --png-level "$level"
done
"$prog" "$@" -o "$out-default.png"
size() { wc -c <"$1"; }
s0=$(size "$out-0.png") s1=$(size "$out-1.png") s9=$(size "$out-9.png")
fail=0
[ "$s0" -gt "$s1" ] || { echo "FAIL: level 0 ($s0 bytes) is not larger than level 1 ($s1)"; fail=1; }
[ "$s9" -le "$s1" ] || { echo "FAIL: level 9 ($s9 bytes) is larger than level 1 ($s1)"; fail=1; }
cmp -s "$out-1.png" "$out-default.png" ||
    { echo "FAIL: the default level wrote other bytes than --png-level 1"; fail=1; }
rm -f "$out"-*.png
exit "$fail"
