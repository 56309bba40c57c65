#!/usr/bin/env bash
# gallery.sh - write the comparison gallery, a page for learners: a table of
# contents by chapter and section of the notes, then every compared scene
# once, as rast draws it, with its caption (what it shows, the notes'
# section, the command that renders it) and its verdict; a toggle under it
# opens OSMesa's picture, rast-diff's difference picture (OSMesa |
# differences | rast), the counts per class and the metrics. A scene that
# failed has its toggle open.
#
#   gallery.sh --compare-dir DIR --out INDEX.html --policy TEXT --scenes LIST
#              [--catalogue SCENES.md]
#
# DIR holds one folder per scene as the comparison (compare.cmake) leaves it; LIST is a
# file naming the scenes, one per line (the suite writes it at configure
# time), so folders of scenes that no longer exist are left out. The
# catalogue (docs/scenes.md) gives each scene's caption and section: its
# table rows "| `NAME.scene`[, `NAME2.scene`] | what it shows | notes | ... |";
# the chapter is the first "§N", "ch.N" or "tutorial N." of the notes cell ("A." for the
# appendix). A scene it does not list goes under "Other scenes", captioned
# by its file's first comment line. Commands name the scene's file
# relative to the catalogue's project (the folder above docs/). A scene
# without a result.json is shown as not run; one whose result.json is not
# newer than DIR/run-id (written when a run starts) as a result of an
# earlier run. The page links the images where
# they are (../compare/NAME/...), so INDEX.html belongs in a sibling of DIR.
#
# Exit 0 when the page was written (whatever the verdicts: the compare tests
# report those), 2 on a usage error or when the page cannot be written.
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=report.sh
. "$here/report.sh"

dir="" out="" policy="" scenes="" catalogue=""
usage() {
    echo "usage: gallery.sh --compare-dir DIR --out INDEX.html --policy TEXT --scenes LIST [--catalogue SCENES.md]" >&2
    exit 2
}
while [ $# -gt 0 ]; do
    case "$1" in
    --compare-dir) dir=${2-}; shift 2 || usage ;;
    --out) out=${2-}; shift 2 || usage ;;
    --policy) policy=${2-}; shift 2 || usage ;;
    --scenes) scenes=${2-}; shift 2 || usage ;;
    --catalogue) catalogue=${2-}; shift 2 || usage ;;
    *) usage ;;
    esac
done
if [ -z "$dir" ] || [ -z "$out" ] || [ -z "$scenes" ]; then
    usage
fi
[ -r "$scenes" ] || { echo "gallery.sh: cannot read $scenes" >&2; exit 2; }
if [ -n "$catalogue" ] && [ ! -r "$catalogue" ]; then
    echo "gallery.sh: cannot read $catalogue" >&2
    exit 2
fi
mkdir -p "$(dirname "$out")" || exit 2

# html TEXT: REPLY = TEXT escaped for HTML (element content and quoted
# attribute values).
html() {
    local s=$1
    s=${s//&/&amp;}
    s=${s//</&lt;}
    s=${s//>/&gt;}
    s=${s//\"/&quot;}
    s=${s//\'/&#39;}
    REPLY=$s
}

# h TEXT: print TEXT escaped for HTML (for the page's fixed parts).
h() {
    html "$1"
    printf '%s' "$REPLY"
}

# url_segment TEXT: REPLY = TEXT as one path segment of a URL: every byte
# but A-Z a-z 0-9 . _ ~ - as %XX. The result needs no HTML escaping.
url_segment() {
    local LC_ALL=C s=$1 i c x out=""
    for ((i = 0; i < ${#s}; i++)); do
        c=${s:i:1}
        case "$c" in
        [A-Za-z0-9._~-]) out+=$c ;;
        *) printf -v x '%%%02X' "'$c"; out+=$x ;;
        esac
    done
    REPLY=$out
}

# Width x height of a PNG from its header (IHDR), "?" if unreadable.
png_size() {
    local b
    b=$(od -An -tu1 -j16 -N8 "$1" 2>/dev/null | tr -s ' \n' ' ') || b=""
    # shellcheck disable=SC2086
    set -- $b
    if [ $# -eq 8 ]; then
        echo "$(((($1 * 256 + $2) * 256 + $3) * 256 + $4))x$(((($5 * 256 + $6) * 256 + $7) * 256 + $8))"
    else
        echo "?"
    fi
}

run_id="$dir/run-id"
[ -f "$run_id" ] || run_id=""

n=0 passed=0 failed=0 errors=0 not_run=0 earlier=0
failed_names=() body=""

# row LABEL VALUE: append a table row to $rows.
row() {
    html "$2"
    rows+="<tr><th>$1</th><td>$REPLY</td></tr>"
}

# metrics_of DIR: fills $rows, $details and $reasons from the loaded report.
metrics_of() {
    local d=$1 verdict=$2 line key stage program
    rows="" details="" reasons=""
    report_reasons
    reasons=$REPLY
    if [ "$verdict" = ERROR ]; then
        report_field failed_stage
        stage=${REPLY//_/ }
        report_string program
        program=$REPLY
        report_field exit_code
        row "error" "$program failed (exit $REPLY, the $stage); its messages below"
        report_string log
        if [ -n "$REPLY" ] && [ -f "$REPLY" ]; then
            html "$(head -c 4000 "$REPLY")"
            details="<pre>$REPLY</pre>"
        fi
        return 0
    fi
    report_field identical_files
    if [ "$REPLY" = true ]; then
        row size "$(png_size "$d/osmesa.png")"
        row identical "every pixel (the two files hold the same bytes)"
        row "max delta" 0
        row MAE 0
        row PSNR "inf dB"
        row policy "none needed: identical files pass at once"
        return 0
    fi
    report_line expected
    line=$REPLY
    line_field "$line" width
    key=$REPLY
    line_field "$line" height
    row size "${key}x$REPLY"
    report_line counts
    line=$REPLY
    if [[ -z $line || $line == *null* ]]; then
        report_line actual
        line=$REPLY
        line_field "$line" width
        key=$REPLY
        line_field "$line" height
        row counts "none: the sizes differ (rast's picture is ${key}x$REPLY)"
    else
        for key in identical within_tolerance shift_accepted failing masked; do
            line_field "$line" "$key"
            row "$key" "$REPLY"
        done
        report_field max_delta
        row "max delta" "$REPLY"
        report_field mae
        row MAE "$REPLY"
        report_field psnr_db
        [ "$REPLY" = null ] && REPLY=inf
        row PSNR "$REPLY dB"
        report_field total
        row "failing clusters" "$REPLY"
        report_field worst_window_shift_accepted
        row "worst window" "$REPLY shift-accepted"
    fi
    report_policy
    row policy "$REPLY"
    if [ "$verdict" != PASS ]; then
        report_details
        html "$REPLY"
        details="<pre>$REPLY</pre>"
    fi
}

# ---- the catalogue: caption and section of each scene ----

declare -A cat_shows=() cat_notes=()
root=""
if [ -n "$catalogue" ]; then
    root=$(cd "$(dirname "$catalogue")/.." && pwd)
    while IFS= read -r line || [ -n "$line" ]; do
        [[ $line == '| `'* ]] || continue
        IFS='|' read -r _ files shows notes _ <<<"$line"
        shows=${shows# } notes=${notes# }
        shows=${shows% } notes=${notes% }
        while [[ $files =~ \`([^\`]+)\.scene\` ]]; do
            cat_shows[${BASH_REMATCH[1]}]=$shows
            cat_notes[${BASH_REMATCH[1]}]=$notes
            files=${files#*"${BASH_REMATCH[0]}"}
        done
    done <"$catalogue"
fi

# The notes' chapters, in the order the contents lists them.
chapters=(1 2 3 4 5 6 A other)
declare -A chapter_title=(
    [1]="Chapter 1: Two-dimensional viewing transformations"
    [2]="Chapter 2: 3-D graphics transformations"
    [3]="Chapter 3: Mathematics of projection"
    [4]="Chapter 4: Complex numbers"
    [5]="Chapter 5: Quaternions"
    [6]="Chapter 6: Rotation by quaternions"
    [A]="Appendix A"
    [other]="Other scenes (tests of the comparison, stages, OpenGL's rules)"
)

# chapter_of NOTES: REPLY = the chapter of the first section NOTES names.
chapter_of() {
    local re='(ch\.|§|tutorial )([0-9]+)|(^|[^a-zA-Z])(A)\.[0-9]'
    REPLY=other
    if [[ $1 =~ $re ]]; then
        REPLY=${BASH_REMATCH[2]:-${BASH_REMATCH[4]}}
    fi
    [ -n "${chapter_title[$REPLY]+x}" ] || REPLY=other
}

# first_comment FILE: REPLY = the first comment line of a scene file.
first_comment() {
    local line
    REPLY=""
    [ -r "$1" ] || return 0
    while IFS= read -r line; do
        if [[ $line == '#'* ]]; then
            line=${line#\#}
            REPLY=${line# }
            return 0
        fi
    done <"$1"
}

declare -A toc=() bodies=()

# scene_section NAME: append the scene's section to its chapter's body and
# its line to the contents, count its verdict.
scene_section() {
    local name=$1 d="$dir/$1" seg id verdict cls note="" rows details reasons
    local f label imgs="" ename scene_path="" shows notes chapter caption command open=""
    url_segment "$name"
    seg=$REPLY
    html "$name"
    ename=$REPLY
    id="scene-$seg"
    n=$((n + 1))
    rows="" details="" reasons=""
    if ! report_load "$d/result.json"; then
        verdict="NOT RUN"
        not_run=$((not_run + 1))
    else
        report_field verdict
        verdict=${REPLY:-FAIL}
        if [ -z "$run_id" ] || [ ! "$d/result.json" -nt "$run_id" ]; then
            note=" <span class=\"earlier\">(from an earlier run)</span>"
            earlier=$((earlier + 1))
        fi
        case "$verdict" in
        PASS) passed=$((passed + 1)) ;;
        ERROR) errors=$((errors + 1)); failed_names+=("$name") ;;
        *) failed=$((failed + 1)); failed_names+=("$name") ;;
        esac
        metrics_of "$d" "$verdict"
    fi
    case "$verdict" in PASS) cls=pass ;; "NOT RUN") cls=notrun ;; *) cls=fail; open=" open" ;; esac

    [ -f "$d/scene-path" ] && scene_path=$(<"$d/scene-path")
    shows=${cat_shows[$name]-} notes=${cat_notes[$name]-}
    if [ -z "$shows" ]; then
        first_comment "$scene_path"
        shows=$REPLY
    fi
    chapter_of "$notes"
    chapter=$REPLY
    [ -n "$root" ] && scene_path=${scene_path#"$root"/}
    html "$shows"
    caption=$REPLY
    html "${notes:-not a section of the notes}"
    notes=$REPLY
    command=""
    if [ -n "$scene_path" ]; then
        html "rast render $scene_path -o $name.png"
        command="<p class=\"cmd\"><code>$REPLY</code></p>"
    fi

    if [ -f "$d/rast.png" ]; then
        imgs="<a href=\"../compare/$seg/rast.png\"><img class=\"main\" src=\"../compare/$seg/rast.png\" alt=\"$ename as rast draws it\"></a>"
    else
        imgs="<div class=\"missing\">no rast.png</div>"
    fi
    local more=""
    for f in osmesa diff; do
        case "$f" in
        osmesa) label="OSMesa (the reference)" ;;
        diff) label="rast-diff: OSMesa | differences | rast" ;;
        esac
        if [ -f "$d/$f.png" ]; then
            more+="<figure class=\"$f\"><a href=\"../compare/$seg/$f.png\"><img src=\"../compare/$seg/$f.png\" loading=\"lazy\" alt=\"$ename: $f\"></a><figcaption>$label</figcaption></figure>"
        else
            more+="<figure class=\"$f missing\"><div>no $f.png</div><figcaption>$label</figcaption></figure>"
        fi
    done
    [ -n "$reasons" ] && { html "$reasons"; reasons=" <span class=\"reasons\">$REPLY</span>"; }
    [ -n "$rows" ] && rows="<table class=\"m\">$rows</table>"

    toc[$chapter]+="<li><a href=\"#$id\">$ename</a> <span class=\"sec\">$notes</span> <span class=\"verdict $cls\">$verdict</span></li>"
    bodies[$chapter]+="<section id=\"$id\" class=\"$cls\">
<h3><a href=\"#$id\">$ename</a> <span class=\"verdict $cls\">$verdict</span>$reasons$note</h3>
<p class=\"caption\">$caption <span class=\"sec\">($notes)</span></p>
$command
$imgs
<details$open><summary>OpenGL's picture and the difference</summary>
<div class=\"row\">$more</div>
$rows
$details
<p class=\"files\">files: <a href=\"../compare/$seg/\">compare/$ename/</a></p>
</details>
</section>
"
}

# section_key NOTES: REPLY = a key that sorts a chapter's scenes by the
# section they come from: §2.6 as 2.6; a chapter's examples and tutorials
# without a section number (ch.6 ex.2, ch.2 tut.10) after its sections.
section_key() {
    local re_sec='§([0-9]+(\.[0-9]+)*)' re_ch='(ch\.|tutorial )([0-9]+)[^0-9]*([0-9]*)'
    REPLY=999
    if [[ $1 =~ $re_sec ]]; then
        REPLY=${BASH_REMATCH[1]}
    elif [[ $1 =~ $re_ch ]]; then
        REPLY="${BASH_REMATCH[2]}.999.${BASH_REMATCH[3]:-0}"
    fi
}

# The scenes in the order of the contents: by chapter, then by section.
ordered=()
while IFS= read -r name || [ -n "$name" ]; do
    [ -n "$name" ] || continue
    section_key "${cat_notes[$name]-}"
    ordered+=("$REPLY"$'\t'"$name")
done <"$scenes"
while IFS=$'\t' read -r _ name; do
    [ -n "$name" ] && scene_section "$name"
done < <(printf '%s\n' "${ordered[@]}" | LC_ALL=C sort -t $'\t' -k1,1V -k2,2)

contents="" body=""
for c in "${chapters[@]}"; do
    [ -n "${toc[$c]+x}" ] || continue
    contents+="<li><a href=\"#chapter-$c\">$(h "${chapter_title[$c]}")</a><ul>${toc[$c]}</ul></li>"
    body+="<h2 id=\"chapter-$c\">$(h "${chapter_title[$c]}")</h2>
${bodies[$c]}"
done

summary="$n scenes: $passed passed, $((failed + errors)) failed"
[ "$errors" -gt 0 ] && summary+=" ($errors with a renderer error)"
[ "$not_run" -gt 0 ] && summary+=", $not_run not run"
[ "$earlier" -gt 0 ] && summary+="; $earlier shown from an earlier run"

failed_list=""
if [ ${#failed_names[@]} -gt 0 ]; then
    failed_list="<p>failed:"
    for name in "${failed_names[@]}"; do
        url_segment "$name"
        failed_list+=" <a href=\"#scene-$REPLY\">$(h "$name")</a>"
    done
    failed_list+="</p>"
fi

tmp="$out.tmp.$$"
cat >"$tmp" <<EOF || { rm -f "$tmp"; exit 2; }
<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>rast: the notes as pictures, checked against OSMesa: $(h "$summary")</title>
<style>
body { font-family: sans-serif; margin: 1em 2em; background: #fafafa; color: #222; }
h1 { font-size: 1.4em; }
h2 { font-size: 1.25em; border-bottom: 2px solid #999; margin-top: 1.5em; }
h3 { font-size: 1.05em; margin-bottom: 0.3em; }
h3 a { color: inherit; text-decoration: none; }
section { border-top: 1px solid #ccc; padding: 0.5em 0 1em; }
.summary { font-size: 1.2em; font-weight: bold; }
.verdict { padding: 0.1em 0.5em; border-radius: 0.3em; color: #fff; font-size: 0.8em; }
.verdict.pass { background: #2a7d2a; }
.verdict.fail { background: #c0392b; }
.verdict.notrun { background: #888; }
.reasons { color: #c0392b; font-weight: normal; }
.earlier { color: #888; font-weight: normal; font-size: 0.9em; }
.caption { margin: 0.2em 0; }
.sec { color: #555; }
.cmd code { background: #eee; padding: 0.1em 0.3em; }
nav ul { margin: 0.2em 0; }
nav li { margin: 0.1em 0; }
img.main { display: block; max-width: 90vw; border: 1px solid #999; image-rendering: pixelated; }
.row { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
figure { margin: 0; }
figure img { display: block; max-width: 30vw; border: 1px solid #999; image-rendering: pixelated; }
figure.diff img { max-width: 90vw; }
.missing, figure.missing div { width: 12em; height: 6em; border: 1px dashed #999; color: #888;
  display: flex; align-items: center; justify-content: center; }
figcaption { font-size: 0.85em; color: #555; }
details { margin-top: 0.5em; }
summary { cursor: pointer; color: #225; }
table.m { border-collapse: collapse; margin-top: 0.5em; font-size: 0.9em; }
table.m th { text-align: left; font-weight: normal; color: #555; padding-right: 1em; }
table.m td { font-family: monospace; }
pre { background: #fff; border: 1px solid #ddd; padding: 0.5em; overflow-x: auto; font-size: 0.85em; }
.files { font-size: 0.85em; }
</style>
</head>
<body>
<h1>The notes as pictures, drawn by rast and checked against OpenGL</h1>
<p class="summary">$(h "$summary")</p>
$failed_list
<p>Each scene is shown once, as <code>rast render</code> draws it, with what it
shows, the section of the notes it comes from and the command that renders
it. Under each, a toggle opens the picture of the reference,
<code>rast-osmesa</code> (OpenGL through OSMesa), and the difference picture of
<code>rast-diff osmesa.png rast.png</code>: red is failing, yellow
shift-accepted, faint blue within tolerance; coordinates in the reports count
from the top-left pixel. Project policy: <code>$(h "$policy")</code>
(docs/validation.md). Labels are rast's alone and are masked.</p>
<nav><h2>Contents</h2><ul>$contents</ul></nav>
$body
</body>
</html>
EOF
mv -f "$tmp" "$out" || { rm -f "$tmp"; exit 2; }
echo "gallery: $summary"
echo "gallery: $out"
