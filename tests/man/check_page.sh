#!/usr/bin/env bash
# check_page.sh - a manual page renders and is in step with the program.
#
#   check_page.sh PAGE PROGRAM [COMMAND...]
#
# PAGE must render with groff's every warning on (-ww) and say nothing; then
# every long option that `PROGRAM --help` prints, and `PROGRAM COMMAND
# --help` for each COMMAND, must appear in the rendered page.
set -u
. "$(dirname "${BASH_SOURCE[0]}")/renders_quietly.sh"
page=$1 prog=$2
shift 2
fail=0

renders_quietly "$page" || fail=1

text=$(groff -man -Tascii -P-cbou "$page" 2>/dev/null)
helps=$("$prog" --help)
for cmd in "$@"; do
    helps+=$'\n'$("$prog" "$cmd" --help)
done
for opt in $(printf '%s\n' "$helps" | grep -oE -- '--[a-z][a-z0-9-]*' | sort -u); do
    grep -qF -- "$opt" <<<"$text" || { echo "FAIL: $page does not mention $opt"; fail=1; }
done
[ "$fail" -eq 0 ] && echo "$page: renders without warnings and names every option of --help"
exit "$fail"
