#!/usr/bin/env bash
# compare_depth.sh - the z-buffer of one scene from rast and from
# rast-osmesa, each written with --depth-out (16-bit grey, near bright),
# judged by rast-diff under the policy given after the paths. It checks the
# buffer `rast render --stages` turns into depth.png.
#
#   compare_depth.sh RAST RAST_OSMESA RAST_DIFF SCENE OUT_DIR POLICY_OPTION...
#
# Exit 0 when rast-diff passes the pair, 1 otherwise (a renderer failed, or
# the buffers differ), 2 on a usage error.
set -u
[ $# -ge 5 ] || { echo "usage: compare_depth.sh RAST OSMESA DIFF SCENE OUT [POLICY...]" >&2; exit 2; }
rast=$1 osmesa=$2 diff=$3 scene=$4 out=$5
shift 5
rm -rf "$out" && mkdir -p "$out" || exit 1
"$rast" render "$scene" -o "$out/rast.png" --depth-out "$out/rast-depth.png" -q \
    >"$out/rast.log" 2>&1 || { echo "rast failed: $out/rast.log" >&2; exit 1; }
"$osmesa" "$scene" -o "$out/osmesa.png" --depth-out "$out/osmesa-depth.png" \
    >"$out/osmesa.log" 2>&1 || { echo "rast-osmesa failed: $out/osmesa.log" >&2; exit 1; }
"$diff" "$out/osmesa-depth.png" "$out/rast-depth.png" "$@" --diff "$out/diff.png"
