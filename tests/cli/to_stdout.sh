#!/usr/bin/env bash
# to_stdout.sh RAST SCENES WORKDIR - `rast render -o -` and `--depth-out -`.
#
# Standard output must carry exactly the bytes `-o FILE` (or `--depth-out
# FILE`) writes, a valid PNG, and nothing else: --trace, --stats and the
# "wrote" line go to standard error. It works into a pipe too. Standard
# output on a terminal is refused: one usage error, exit 2, nothing on it.
# -o - together with --depth-out - is refused.
set -u
rast=$1 scenes=$2 work=$3/to-stdout
rm -rf "$work"
mkdir -p "$work"
cd "$work" || exit 1
fail=0
complain() { echo "FAIL: $*"; fail=1; }
scene=$scenes/cube-perspective.scene
png_magic() { head -c 8 "$1" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a"; }

"$rast" render -q "$scene" --size 64x48 -o file.png --depth-out file-depth.png ||
    complain "the reference render failed"

# The picture on standard output, with everything else that prints.
"$rast" render "$scene" --size 64x48 -o - --depth-out depth.png --trace --stats \
    >stdout.png 2>stderr.txt || complain "-o - failed: $(head -c 400 stderr.txt)"
png_magic stdout.png || complain "standard output is not a PNG"
cmp -s stdout.png file.png || complain "standard output differs from -o file.png"
cmp -s depth.png file-depth.png || complain "--depth-out beside -o - differs"
grep -q '^vertex 0$' stderr.txt || complain "--trace is not on standard error"
grep -Eq '^triangles: [0-9]+ in' stderr.txt || complain "--stats is not on standard error"
grep -Eq '^rast: wrote standard output \(64x48\)$' stderr.txt ||
    complain "the wrote line is not on standard error"

# The depth on standard output.
"$rast" render -q "$scene" --size 64x48 -o colour.png --depth-out - >stdout-depth.png ||
    complain "--depth-out - failed"
cmp -s stdout-depth.png file-depth.png || complain "--depth-out - differs from --depth-out FILE"
cmp -s colour.png file.png || complain "-o beside --depth-out - differs"

# Into a pipe.
"$rast" render -q "$scene" --size 64x48 -o - | cat >piped.png
cmp -s piped.png file.png || complain "the PNG through a pipe differs"

# Both on standard output: a usage error.
"$rast" render -q "$scene" -o - --depth-out - >both.out 2>both.err
rc=$?
[ "$rc" -eq 2 ] || complain "-o - --depth-out -: exit $rc, expected 2"
[ ! -s both.out ] || complain "-o - --depth-out -: something was written"

# A terminal: a usage error (script(1) gives the command a terminal).
for opt in "-o -" "-o x.png --depth-out -"; do
    script -qec "'$rast' render -q --size 8x8 $opt 2>tty.err; echo \"rc=\$?\" >tty.rc" /dev/null \
        >tty.out </dev/null
    grep -qx 'rc=2' tty.rc || complain "$opt on a terminal: $(cat tty.rc)"
    grep -q '^rast render: standard output is a terminal' tty.err ||
        complain "$opt on a terminal: $(head -n 1 tty.err)"
    [ ! -s tty.out ] || complain "$opt on a terminal: something was written to it"
    [ ! -e x.png ] || complain "$opt on a terminal: x.png was written"
done

cd / && [ "$fail" -eq 0 ] && rm -rf "$work"
exit $fail
