#!/usr/bin/env bash
# bad_input.sh RAST SCENE WORKDIR - one bad scene through the real command.
#
# SCENE's first line is `# expect: RE`, an extended regular expression the
# error line must match. `rast render SCENE -o OUT --depth-out DEPTH`, with
# OUT an existing file, must:
#   - exit 1;
#   - print exactly one error line `FILE:LINE:COL: error: MESSAGE` on stderr,
#     matching RE, followed only by `  included from FILE:LINE:COL` lines;
#   - print nothing on stdout;
#   - leave OUT byte for byte as it was, write no DEPTH and leave no other
#     file (a temporary one, say) in WORKDIR.
set -u
rast=$1 scene=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
out="$work/keep.png" depth="$work/depth.png"
printf 'an earlier picture that a failed render must not touch\n' >"$out"
cp "$out" "$work.before"
expect=$(sed -n '1s/^# expect: //p' "$scene")
"$rast" render "$scene" -o "$out" --depth-out "$depth" >"$work.stdout" 2>"$work.stderr"
rc=$?
fail=0
complain() { echo "FAIL: $*"; fail=1; }
[ "$rc" -eq 1 ] || complain "exit code $rc, expected 1"
[ -n "$expect" ] || complain "$scene has no '# expect: RE' first line"
first=$(head -n 1 "$work.stderr")
echo "$first" | grep -Eq -- '^[^ ].*:[0-9]+:[0-9]+: error: ' || complain "not a located error: $first"
echo "$first" | grep -Eq -- "$expect" || complain "the error does not match /$expect/"
if tail -n +2 "$work.stderr" | grep -Evq -- '^  included from .+:[0-9]+:[0-9]+$'; then
    complain "stderr has more than the error and its include chain"
fi
[ "$(grep -c 'error' "$work.stderr")" -eq 1 ] || complain "more than one error line"
[ ! -s "$work.stdout" ] || complain "stdout is not empty"
cmp -s "$out" "$work.before" || complain "$out changed"
[ ! -e "$depth" ] || complain "$depth was written"
left=$(ls -A "$work" | grep -vx 'keep.png')
[ -z "$left" ] || complain "left behind in $work: $left"
if [ "$fail" -ne 0 ]; then
    echo "--- $rast render $scene -o $out --depth-out $depth"
    echo "--- stderr:"; head -c 4000 "$work.stderr"
    exit 1
fi
rm -rf "$work" "$work.before" "$work.stdout" "$work.stderr"
exit 0
