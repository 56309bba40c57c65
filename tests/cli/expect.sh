#!/usr/bin/env bash
# expect.sh - run a command and check how it ended, for command-line tests.
#
#   expect.sh [--code N] [--stdout RE] [--stderr RE] [--no-stdout] [--no-stderr]
#             [--stdout-lacks RE] [--stderr-lacks RE] [--untouched FILE] [--absent FILE]
#             [--exists FILE] [--stdin FILE] -- COMMAND [ARG...]
#
# --untouched FILE: FILE must hold the same bytes after the command as before.
# --absent FILE: FILE must not exist afterwards. --exists FILE: it must.
# Regular expressions are grep -E patterns matched against the whole output.
set -u
code=0 out_re="" err_re="" out_lacks="" err_lacks="" no_out=0 no_err=0 stdin=/dev/null
untouched=() absent=() exists=()
while [ $# -gt 0 ]; do
    case "$1" in
    --code) code=$2; shift 2 ;;
    --stdout) out_re=$2; shift 2 ;;
    --stderr) err_re=$2; shift 2 ;;
    --stdout-lacks) out_lacks=$2; shift 2 ;;
    --stderr-lacks) err_lacks=$2; shift 2 ;;
    --no-stdout) no_out=1; shift ;;
    --no-stderr) no_err=1; shift ;;
    --untouched) untouched+=("$2"); shift 2 ;;
    --absent) absent+=("$2"); shift 2 ;;
    --exists) exists+=("$2"); shift 2 ;;
    --stdin) stdin=$2; shift 2 ;;
    --) shift; break ;;
    *) echo "expect.sh: unknown option $1" >&2; exit 2 ;;
    esac
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for f in "${untouched[@]}"; do cp -p "$f" "$tmp/before.$(basename "$f")"; done
"$@" <"$stdin" >"$tmp/out" 2>"$tmp/err"
rc=$?
fail=0
complain() { echo "FAIL: $*"; fail=1; }
[ "$rc" -eq "$code" ] || complain "exit code $rc, expected $code"
if [ -n "$out_re" ] && ! grep -Eq -- "$out_re" "$tmp/out"; then complain "stdout does not match /$out_re/"; fi
if [ -n "$err_re" ] && ! grep -Eq -- "$err_re" "$tmp/err"; then complain "stderr does not match /$err_re/"; fi
if [ -n "$out_lacks" ] && grep -Eq -- "$out_lacks" "$tmp/out"; then complain "stdout matches /$out_lacks/"; fi
if [ -n "$err_lacks" ] && grep -Eq -- "$err_lacks" "$tmp/err"; then complain "stderr matches /$err_lacks/"; fi
[ "$no_out" -eq 0 ] || [ ! -s "$tmp/out" ] || complain "stdout is not empty"
[ "$no_err" -eq 0 ] || [ ! -s "$tmp/err" ] || complain "stderr is not empty"
for f in "${untouched[@]}"; do cmp -s "$f" "$tmp/before.$(basename "$f")" || complain "$f changed"; done
for f in "${absent[@]}"; do [ ! -e "$f" ] || complain "$f exists"; done
for f in "${exists[@]}"; do [ -s "$f" ] || complain "$f missing or empty"; done
if [ "$fail" -ne 0 ]; then
    echo "--- command: $*"
    echo "--- stdout:"; head -c 4000 "$tmp/out"
    echo "--- stderr:"; head -c 4000 "$tmp/err"
    exit 1
fi
exit 0
