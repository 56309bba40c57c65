#!/usr/bin/env bash
# check.sh - run rast-bench and check what it printed.
#
#   check.sh [--code N] [--has RE]... [--lacks RE]... [--stderr RE] [--no-stdout]
#            [--json PYTHON CHECKER [CHECKER ARGS...] --end-json] -- COMMAND [ARG...]
#
# --has RE: some line of stdout matches (grep -E); --lacks RE: none does.
# --json runs `PYTHON CHECKER STDOUT-FILE ARGS...` (up to --end-json), which
# must exit 0. Prints the output when a check fails.
set -u
code=0 err_re="" no_out=0
has=() lacks=() json=()
while [ $# -gt 0 ]; do
    case "$1" in
    --code) code=$2; shift 2 ;;
    --has) has+=("$2"); shift 2 ;;
    --lacks) lacks+=("$2"); shift 2 ;;
    --stderr) err_re=$2; shift 2 ;;
    --no-stdout) no_out=1; shift ;;
    --json) shift; while [ $# -gt 0 ] && [ "$1" != "--end-json" ]; do json+=("$1"); shift; done; shift ;;
    --) shift; break ;;
    *) echo "check.sh: unknown option $1" >&2; exit 2 ;;
    esac
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$@" </dev/null >"$tmp/out" 2>"$tmp/err"
rc=$?
fail=0
complain() { echo "FAIL: $*"; fail=1; }
[ "$rc" -eq "$code" ] || complain "exit code $rc, expected $code"
for re in "${has[@]}"; do
    grep -Eq -- "$re" "$tmp/out" || complain "stdout has no line matching /$re/"
done
for re in "${lacks[@]}"; do
    ! grep -Eq -- "$re" "$tmp/out" || complain "stdout has a line matching /$re/"
done
if [ -n "$err_re" ] && ! grep -Eq -- "$err_re" "$tmp/err"; then complain "stderr does not match /$err_re/"; fi
[ "$no_out" -eq 0 ] || [ ! -s "$tmp/out" ] || complain "stdout is not empty"
if [ "${#json[@]}" -gt 0 ]; then
    "${json[0]}" "${json[1]}" "$tmp/out" "${json[@]:2}" || complain "the JSON check failed"
fi
if [ "$fail" -ne 0 ]; then
    echo "--- command: $*"
    echo "--- stdout:"; head -c 6000 "$tmp/out"
    echo "--- stderr:"; head -c 4000 "$tmp/err"
    exit 1
fi
exit 0
