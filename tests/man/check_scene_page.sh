#!/usr/bin/env bash
# check_scene_page.sh - rast-scene(5) renders and lists every statement.
#
#   check_scene_page.sh PAGE SCENE_FORMAT_MD
#
# PAGE must render with groff's every warning on (-ww) and say nothing; then
# every statement line of SCENE_FORMAT_MD's section 13 (its code blocks,
# which test_scene_words checks against the parser's tables) must appear in
# the rendered page as its usage, the part before a bracketed note.
set -u
. "$(dirname "${BASH_SOURCE[0]}")/renders_quietly.sh"
page=$1 doc=$2
fail=0

renders_quietly "$page" || fail=1

# A wide line, so that no usage is broken across two.
text=$(groff -man -Tascii -P-cbou -rLL=400n "$page" 2>/dev/null)
usages=$(awk '/^## 13\./ { on = 1; next } /^## / { on = 0 }
              on && /^```/ { code = !code; next }
              on && code' "$doc" | sed -E 's/  +\(.*$//; s/ +$//')
[ -n "$usages" ] || { echo "FAIL: no statement lines found in section 13 of $doc"; exit 1; }
count=0
while IFS= read -r usage; do
    count=$((count + 1))
    grep -qF -- "$usage" <<<"$text" || { echo "FAIL: $page does not list: $usage"; fail=1; }
done <<<"$usages"
[ "$fail" -eq 0 ] && echo "$page: renders without warnings and lists all $count statement lines"
exit "$fail"
