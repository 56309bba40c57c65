#!/usr/bin/env bash
# compare_scene.sh - render one scene with rast and with rast-osmesa, and
# judge the two pictures with rast-diff under the project's policy.
#
#   compare_scene.sh --rast RAST --osmesa RAST_OSMESA --diff RAST_DIFF
#                    --out DIR [--note TEXT] SCENE [-- POLICY_OPTION...]
#
# Writes into DIR (made if missing; its previous results removed first):
#   rast.png      rast render SCENE
#   osmesa.png    rast-osmesa SCENE (the reference)
#   diff.png      rast-diff's picture: OSMesa | differences | rast
#   labels.txt    the boxes of the scene's labels (rast render --label-boxes):
#                 OpenGL has no call for them, so each is a rast-diff --mask
#                 and everything outside them is compared
#   circle.txt    a circular 2D window's viewport circle (rast render
#                 --circle-mask), empty for other scenes: OpenGL has no
#                 circular clip, so the pixels outside it are masked
#                 (rast-diff --mask-outside-ellipse); test_window2d_circle
#                 checks rast's pixels there on their own
#   result.json   rast-diff --json (or, when a renderer failed, a short
#                 report with "verdict": "ERROR" and the failed stage)
#   rast.log, osmesa.log   the renderers' messages
#   scene-path    the scene file's absolute path, for the gallery's caption
#   run-id        copied from DIR/../run-id when there is one, so that the
#                 gallery can tell this run's results from older ones
#
# Exit 0 when rast-diff passes the pair, 1 when it does not or a renderer
# failed, 2 on a usage error. On anything but a pass it prints where the
# files are, and the failing clusters and worst pixels.
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=report.sh
. "$here/report.sh"

rast="" osmesa="" diff="" out="" note="" scene=""
usage() {
    echo "usage: compare_scene.sh --rast R --osmesa O --diff D --out DIR [--note TEXT] SCENE [-- POLICY...]" >&2
    exit 2
}
while [ $# -gt 0 ]; do
    case "$1" in
    --rast) rast=${2-}; shift 2 || usage ;;
    --osmesa) osmesa=${2-}; shift 2 || usage ;;
    --diff) diff=${2-}; shift 2 || usage ;;
    --out) out=${2-}; shift 2 || usage ;;
    --note) note=${2-}; shift 2 || usage ;;
    --) shift; break ;;
    -*) echo "compare_scene.sh: unknown option $1" >&2; usage ;;
    *) [ -z "$scene" ] || usage; scene=$1; shift ;;
    esac
done
if [ -z "$rast" ] || [ -z "$osmesa" ] || [ -z "$diff" ] || [ -z "$out" ] || [ -z "$scene" ]; then
    usage
fi
policy=("$@")

mkdir -p "$out" || exit 2
out=$(cd "$out" && pwd)
rm -f "$out/rast.png" "$out/osmesa.png" "$out/diff.png" "$out/result.json" "$out/labels.txt" \
    "$out/circle.txt" \
    "$out/rast.log" "$out/osmesa.log" "$out/run-id" "$out/scene-path"
[ -f "$out/../run-id" ] && cp "$out/../run-id" "$out/run-id"
if [ "$scene" != - ] && [ -d "$(dirname "$scene")" ]; then
    echo "$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")" >"$out/scene-path"
fi

name=$(basename "$out")
[ -n "$note" ] && echo "compare $name: policy override: $note"

where() {
    echo "compare $name: the files are in $out/"
    echo "  rast.png     $out/rast.png"
    echo "  osmesa.png   $out/osmesa.png"
    echo "  diff.png     $out/diff.png   (OSMesa | differences | rast)"
    echo "  result.json  $out/result.json"
    echo "  gallery      $(dirname "$(dirname "$out")")/gallery/index.html (written after the run)"
}

# A renderer that fails leaves a short report saying which one, so that the
# gallery can show it; its messages are in STAGE.log.
render_failed() { # stage exit_code
    cat >"$out/result.json" <<EOF
{
  "verdict": "ERROR",
  "exit_code": $2,
  "reasons": ["$1_failed"],
  "identical_files": false,
  "failed_stage": "$1"
}
EOF
    echo "compare $name: ERROR: $1 failed (exit $2) on $scene:"
    sed 's/^/  /' "$out/$1.log"
    where
    exit 1
}

"$rast" render "$scene" -o "$out/rast.png" --label-boxes "$out/labels.txt" \
    --circle-mask "$out/circle.txt" >"$out/rast.log" 2>&1 || render_failed rast $?
"$osmesa" "$scene" -o "$out/osmesa.png" >"$out/osmesa.log" 2>&1 || render_failed osmesa $?

masks=()
while IFS= read -r box; do
    masks+=(--mask "$box")
done <"$out/labels.txt"
# A circular 2D window: GL has no circular clip, so OSMesa's picture is the
# bounding square's; only the pixels inside the circle are compared.
while IFS= read -r circle; do
    masks+=(--mask-outside-ellipse "$circle")
done <"$out/circle.txt"

"$diff" "$out/osmesa.png" "$out/rast.png" --diff "$out/diff.png" --json "${policy[@]}" "${masks[@]}" \
    >"$out/result.json"
code=$?
if [ ! -s "$out/result.json" ] || [ "$code" -eq 2 ]; then
    echo "compare $name: ERROR: rast-diff failed (exit $code)"
    where
    exit 1
fi

report_load "$out/result.json"
report_field verdict
verdict=$REPLY
# size: REPLY = "WxH" of the expected or the actual image.
size() {
    report_line "$1"
    local line=$REPLY w
    line_field "$line" width
    w=$REPLY
    line_field "$line" height
    REPLY="${w}x$REPLY"
}
report_field identical_files
if [ "$REPLY" = true ]; then
    summary="identical files"
else
    report_counts
    if [ -z "$REPLY" ]; then
        size expected
        summary="no counts: OSMesa's picture is $REPLY"
        size actual
        summary+=", rast's $REPLY"
    else
        summary=$REPLY
        report_field max_delta
        summary+="; max delta $REPLY"
        report_field mae
        summary+=", MAE $REPLY"
        report_field psnr_db
        summary+=", PSNR $REPLY dB"
    fi
fi
report_reasons
echo "compare $name: $verdict${REPLY:+ ($REPLY)}: $summary"
report_policy
echo "  policy: $REPLY"
if [ "$code" -eq 0 ] && [ "$verdict" = PASS ]; then
    exit 0
fi
report_details
printf '%s\n' "$REPLY"
where
exit 1
