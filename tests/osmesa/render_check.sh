#!/usr/bin/env bash
# render_check.sh - render a scene with rast-osmesa, then check its pixels.
#
#   render_check.sh RAST_OSMESA PNG_PIXEL OUT.png [RAST-OSMESA ARGS...] -- [CHECKS...]
#
# Runs `RAST_OSMESA ARGS... -o OUT.png`, which must exit 0, then
# `PNG_PIXEL OUT.png CHECKS...` (X Y #rrggbb triples, or --size W H first).
set -u
osmesa=$1 pixel=$2 out=$3
shift 3
args=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do args+=("$1"); shift; done
[ $# -gt 0 ] && shift
rm -f "$out"
if ! "$osmesa" "${args[@]}" -o "$out"; then
    echo "FAIL: $osmesa ${args[*]} -o $out exited $?"
    exit 1
fi
if ! "$pixel" "$out" "$@"; then
    echo "FAIL: pixels of $out (rast-osmesa ${args[*]})"
    exit 1
fi
exit 0
