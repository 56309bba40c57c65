#!/usr/bin/env bash
# selftest.sh - tests of the comparison machinery itself: the comparisons
# rast_compare (compare.cmake, through rast_add_image_test) makes, on their
# pass, fail and error paths, and gallery.sh's page (summary, verdicts,
# escaping of odd scene names, scenes not run, results of an earlier run).
#
#   selftest.sh CMAKE CTEST RAST_SOURCE_DIR RAST RAST_OSMESA RAST_DIFF WORK_DIR
#
# The comparisons are the tests of a small project (selftest/CMakeLists.txt)
# configured in WORK_DIR/build and run one at a time with CTEST. They use
# tests/compare/data/selftest.scene (both renderers draw it alike) and
# selftest-moved.scene (the same triangle 2 pixels higher). Exit 0 when every
# check holds; otherwise it names each failed check and exits 1.
set -u
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ $# -ne 7 ]; then
    echo "usage: selftest.sh CMAKE CTEST RAST_SOURCE_DIR RAST RAST_OSMESA RAST_DIFF WORK_DIR" >&2
    exit 2
fi
cmake=$1 ctest=$2 src=$3 rast=$4 osmesa=$5 diff=$6 work=$7
data="$here/data"
policy=(--tolerance 1 --radius 1 --shift-budget 0 --shift-window-max 0)

rm -rf "$work"
mkdir -p "$work/compare" || exit 2
failures=0
check() { # description, then a command that must succeed
    local what=$1
    shift
    if "$@"; then
        echo "ok: $what"
    else
        echo "FAILED: $what"
        failures=$((failures + 1))
    fi
}
has() { grep -q -F -- "$2" "$1"; }
lacks() { ! grep -q -F -- "$2" "$1"; }

# The stand-in renderers: an OSMesa that draws the triangle moved, and a
# rast and an OSMesa that fail.
printf '#!/usr/bin/env bash\nshift\nexec "%s" "%s" "$@"\n' "$osmesa" "$data/selftest-moved.scene" \
    >"$work/moved-osmesa.sh"
for who in rast osmesa; do
    printf '#!/usr/bin/env bash\necho "broken-%s: error: nothing drawn" >&2\nexit 1\n' "$who" \
        >"$work/broken-$who.sh"
done
chmod +x "$work/moved-osmesa.sh" "$work/broken-rast.sh" "$work/broken-osmesa.sh"

if ! "$cmake" -S "$here/selftest" -B "$work/build" -DRAST_SOURCE_DIR="$src" -DRAST="$rast" \
    -DOSMESA="$osmesa" -DRAST_DIFF_EXECUTABLE="$diff" -DWORK="$work" >"$work/configure.out" 2>&1; then
    echo "selftest: the comparisons' project does not configure:"
    cat "$work/configure.out"
    exit 1
fi

compare() { # name: run compare_NAME; its output in $work/NAME.out, its exit code in NAME.code
    "$ctest" --test-dir "$work/build" -R "^compare_$1\$" -V >"$work/$1.out" 2>&1
    echo $? >"$work/$1.code"
}
code_is() { [ "$(cat "$work/$1.code")" = "$2" ]; }
code_not() { [ "$(cat "$work/$1.code")" != "$2" ]; }
files_of() { # name: the four result files exist and are not empty
    local f
    for f in rast.png osmesa.png diff.png result.json; do
        [ -s "$work/compare/$1/$f" ] || return 1
    done
}
differs() { # the policy fails rast.png of folder NAME against its osmesa.png
    "$diff" "$work/compare/$1/osmesa.png" "$work/compare/$1/rast.png" "${policy[@]}" >/dev/null 2>&1
    [ $? = 1 ]
}

# A run id, as compare_prepare leaves it.
echo "selftest-run" >"$work/compare/run-id"

# 1. Both renderers agree: the test passes and leaves the four files, the
# verdict PASS and a summary.
compare same
check "a matching pair passes" code_is same 0
check "a matching pair leaves its four files" files_of same
check "a matching pair's result says PASS" has "$work/compare/same/result.json" '"verdict": "PASS"'
check "the log gives the verdict and the counts" has "$work/same.out" "compare_same: PASS: identical"
check "the gallery gets the scene's path" has "$work/compare/same/scene-path" "$data/selftest.scene"

# 1b. A label: rast writes its box, the comparison masks it and passes;
# without the mask the same pair fails. Its note is printed.
compare label
check "a labelled pair passes" code_is label 0
check "the label's box is written" has "$work/compare/label/labels.txt" "8,9,11,15"
check "the label's box is masked" lacks "$work/compare/label/result.json" '"masked": 0,'
check "without the mask the label fails" differs label
check "the note is printed" has "$work/label.out" "compare_label: note: the label is masked"

# 1c. A circular 2D window: rast writes its circle, the comparison masks
# what lies outside it and passes; without the mask the pair fails.
compare circle
check "a circular window passes" code_is circle 0
check "the circle is written" has "$work/compare/circle/circle.txt" "16,16,16,16"
check "the circle's outside is masked" lacks "$work/compare/circle/result.json" '"masked": 0,'
check "without the mask the circle fails" differs circle

# 2. The reference differs: the test fails, keeps the files and says where.
compare moved
check "a differing pair fails" code_not moved 0
check "a differing pair leaves its four files" files_of moved
check "a differing pair's result says FAIL" has "$work/compare/moved/result.json" '"verdict": "FAIL"'
check "the log gives the verdict and reasons" has "$work/moved.out" "compare_moved: FAIL (failing_pixels"
check "the log lists the failing clusters" has "$work/moved.out" '"failing_clusters"'
check "the log says where the diff picture is" has "$work/moved.out" "$work/compare/moved/diff.png"
check "the log says where the report is" has "$work/moved.out" "$work/compare/moved/result.json"

# 2b. A reference rendered at test time is never updated: with
# RAST_UPDATE_REFERENCES=1 the pair is judged as always, and it says so.
RAST_UPDATE_REFERENCES=1 compare moved
check "RAST_UPDATE_REFERENCES=1 does not pass a differing pair" code_not moved 0
check "RAST_UPDATE_REFERENCES=1 says there is nothing to update" \
    has "$work/moved.out" "RAST_UPDATE_REFERENCES=1: nothing to update"
check "RAST_UPDATE_REFERENCES=1 leaves OSMesa's picture" differs moved

# 3. A renderer fails: the test fails, an ERROR report names it, its message
# is kept, and the picture of an earlier run is gone.
mkdir -p "$work/compare/broken" && cp "$work/compare/same/rast.png" "$work/compare/broken/rast.png"
compare broken
check "a failing renderer fails the test" code_not broken 0
check "its report says ERROR" has "$work/compare/broken/result.json" '"verdict": "ERROR"'
check "its report names the stage" has "$work/compare/broken/result.json" '"failed_stage": "command"'
check "its report names the program" has "$work/compare/broken/result.json" '"program": "broken-rast.sh"'
check "its report names the log" has "$work/compare/broken/result.json" "\"log\": \"$work/compare/broken/rast.log\""
check "the log shows the renderer's message" has "$work/broken.out" "broken-rast: error: nothing drawn"
check "no stale picture is left behind" test ! -e "$work/compare/broken/rast.png"
compare broken_reference
check "a failing reference renderer fails the test" code_not broken_reference 0
check "its report names the reference stage" \
    has "$work/compare/broken_reference/result.json" '"failed_stage": "reference_command"'
check "its message is kept" has "$work/compare/broken_reference/osmesa.log" "broken-osmesa: error: nothing drawn"

# 3b. The z-buffers: a 16-bit pair that passes leaves neither report nor picture.
compare depth
check "matching z-buffers pass" code_is depth 0
check "both z-buffers are written" \
    test -s "$work/compare/depth/osmesa-depth.png" -a -s "$work/compare/depth/rast-depth.png"
check "a passing depth pair leaves no report" test ! -e "$work/compare/depth/result.json"
check "... and no difference picture" test ! -e "$work/compare/depth/diff.png"

# 4. The gallery. An odd name (HTML and URL specials) gets a copy of a
# result; one scene has no result; one holds a result of an earlier run.
odd="we<i>rd & 'odd' \"name\" #1"
cp -r "$work/compare/same" "$work/compare/$odd"
cp -r "$work/compare/same" "$work/compare/earlier"
touch -d 2000-01-01 "$work/compare/earlier/result.json"
printf '%s\n' same moved broken "$odd" never-run earlier >"$work/scenes.list"
page="$work/gallery/index.html"
# A catalogue in the form of docs/scenes.md names two of them.
mkdir -p "$work/docs"
cat >"$work/docs/scenes.md" <<'EOF'
| file | what it shows | notes | features |
|---|---|---|---|
| `same.scene` | one flat triangle & its colour | §1.2 example | triangles |
| `earlier.scene`, `never-run.scene` | an older result | ch.6 ex.2 | none |
EOF
bash "$here/gallery.sh" --compare-dir "$work/compare" --out "$page" \
    --policy "--tolerance 1 <&>" --scenes "$work/scenes.list" \
    --catalogue "$work/docs/scenes.md" >"$work/gallery.out" 2>&1
echo $? >"$work/gallery.code"
check "the gallery is written" code_is gallery 0
check "the gallery's summary counts every verdict" \
    has "$page" "6 scenes: 3 passed, 2 failed (1 with a renderer error), 1 not run; 1 shown from an earlier run"
check "the summary is printed too" has "$work/gallery.out" "gallery: 6 scenes: 3 passed"
check "the failed scenes are listed at the top" has "$page" '<a href="#scene-broken">broken</a> <a href="#scene-moved">moved</a>'
check "a failure shows its reasons" has "$page" '<span class="reasons">failing_pixels, shift_budget, shift_window</span>'
check "a failure shows its clusters" has "$page" '&quot;failing_clusters&quot;'
check "a failure shows the three pictures" has "$page" '<img src="../compare/moved/diff.png"'
check "a renderer error shows its message" has "$page" "broken-rast: error: nothing drawn"
check "a missing picture is said missing" has "$page" "no rast.png"
check "a scene without a result is not run" has "$page" '<span class="verdict notrun">NOT RUN</span>'
check "an older result is marked" has "$page" "(from an earlier run)"
check "an odd name is escaped in the text" \
    has "$page" "we&lt;i&gt;rd &amp; &#39;odd&#39; &quot;name&quot; #1"
check "an odd name is percent-encoded in links" \
    has "$page" 'src="../compare/we%3Ci%3Erd%20%26%20%27odd%27%20%22name%22%20%231/rast.png"'
check "no odd name is left raw" lacks "$page" "$odd"
check "the policy text is escaped" has "$page" "--tolerance 1 &lt;&amp;&gt;"
check "metrics of a comparison are shown" has "$page" "<th>failing</th><td>43</td>"
check "identical files are shown as such" has "$page" "the two files hold the same bytes"
count() { grep -o -F -- "$2" "$1" | wc -l; }
check "the contents has the chapters, in order" \
    test "$(grep -o 'href="#chapter-[^"]*"' "$page" | tr '\n' ' ')" = \
    'href="#chapter-1" href="#chapter-6" href="#chapter-other" '
check "the contents names a scene's section" \
    has "$page" '<li><a href="#scene-same">same</a> <span class="sec">§1.2 example</span>'
check "a catalogued scene has its caption, escaped" has "$page" "one flat triangle &amp; its colour"
check "a scene not catalogued is captioned by its comment" \
    has "$page" "Test of the comparison driver (tests/compare/selftest.sh), not a picture of"
check "a scene not catalogued is under Other scenes" has "$page" '<h2 id="chapter-other">Other scenes'
check "the caption gives the command" has "$page" "<code>rast render $data/selftest.scene -o same.png</code>"
check "each scene's picture is shown once" test "$(count "$page" 'src="../compare/same/rast.png"')" = 1
check "OSMesa's picture and the diff are behind a toggle" \
    has "$page" "<details><summary>OpenGL's picture and the difference</summary>"
check "a failure's toggle is open" has "$page" '<details open><summary>'
check "the reference is in the toggle" has "$page" 'src="../compare/same/osmesa.png"'
check "no scene is shown twice" test "$(count "$page" 'src="../compare/moved/diff.png"')" = 1

if [ "$failures" -gt 0 ]; then
    echo "selftest: $failures check(s) failed; outputs in $work"
    exit 1
fi
echo "selftest: all checks passed"
