#!/usr/bin/env bash
# outputs_not_inputs.sh RAST RAST_OSMESA RAST_DIFF WORKDIR - an output may not
# be an input, nor another output.
#
# The scene file, an included file and an OBJ file given as -o or
# --depth-out (by their own names, through ./, a symbolic link, a hard link,
# as the file standard input was redirected from, or as standard output
# with -o - appended to the scene), and -o and
# --depth-out naming one file (existing or new): each must be refused with
# one error line, exit 2, before anything is written, and leave every file
# as it was. The same for rast-osmesa, and for rast-diff's --diff against
# either PNG it compares. RAST_OSMESA or RAST_DIFF may be "none" (not built).
set -u
rast=$1 osmesa=${2/#none/} diff=${3/#none/} work=$4/outputs-not-inputs
rm -rf "$work"
mkdir -p "$work/parts" "$work/models"
cd "$work" || exit 1
fail=0
complain() { echo "FAIL: $*"; fail=1; }

printf 'v 0 0 -3\nv 1 0 -3\nv 0 1 -3\nf 1 2 3\n' >models/tri.obj
printf 'object obj "../models/tri.obj"\n' >parts/part.scene
printf 'size 16 16\ninclude "parts/part.scene"\nobject cube\n' >s.scene
printf 'a picture\n' >old.png
ln -s s.scene scene-link.png
ln s.scene scene-hardlink.png

snapshot() { find . -printf '%p %s %T@\n' | sort; find . -type f -exec md5sum {} + | sort; }

# refused REGEX STDIN COMMAND...: exit 2, one line on stderr matching REGEX,
# and no file changed, created or removed.
refused() {
    local re=$1 in=$2
    shift 2
    local before after
    before=$(snapshot)
    "$@" <"$in" >"$work.out" 2>"$work.err"
    local rc=$?
    after=$(snapshot)
    [ "$rc" -eq 2 ] || complain "$*: exit $rc, expected 2"
    [ "$(wc -l <"$work.err")" -eq 1 ] || complain "$*: not one line on stderr"
    grep -Eq -- "$re" "$work.err" || complain "$*: stderr does not match /$re/: $(cat "$work.err")"
    [ ! -s "$work.out" ] || complain "$*: stdout is not empty"
    [ "$before" = "$after" ] || complain "$*: files changed"
}

over='would overwrite the input'
for prog in "$rast render" "$osmesa"; do
    [ "$prog" != "" ] || continue
    name=$(basename "${prog%% *}")
    # shellcheck disable=SC2086
    {
        refused "^$name: error: -o 's\\.scene' $over 's\\.scene'; nothing was written$" /dev/null \
            $prog s.scene -o s.scene
        refused "^$name: error: -o '\\./s\\.scene' $over 's\\.scene'" /dev/null $prog s.scene -o ./s.scene
        refused "^$name: error: -o 'scene-link\\.png' $over 's\\.scene'" /dev/null \
            $prog s.scene -o scene-link.png
        refused "^$name: error: -o 'scene-hardlink\\.png' $over 's\\.scene'" /dev/null \
            $prog s.scene -o scene-hardlink.png
        refused "^$name: error: --depth-out 'parts/part\\.scene' $over 'parts/part\\.scene'" /dev/null \
            $prog s.scene -o new.png --depth-out parts/part.scene
        refused "^$name: error: -o 'models/tri\\.obj' $over 'parts/\\.\\./models/tri\\.obj'" /dev/null \
            $prog s.scene -o models/tri.obj
        refused "^$name: error: -o 's\\.scene' $over '<stdin>'" s.scene $prog - -o s.scene
        refused "^$name: error: -o 'new\\.png' and --depth-out '\\./new\\.png' name the same file" \
            /dev/null $prog s.scene -o new.png --depth-out ./new.png
        refused "^$name: error: -o 'old\\.png' and --depth-out '$work/old\\.png' name the same file" \
            /dev/null $prog s.scene -o old.png --depth-out "$work/old.png"
    }
done

# rast's -o -: standard output appended to the scene is the scene.
before=$(snapshot)
"$rast" render s.scene -o - >>s.scene 2>"$work.err"
rc=$?
after=$(snapshot)
[ "$rc" -eq 2 ] || complain "-o - >>s.scene: exit $rc, expected 2"
grep -Eq "^rast: error: -o '-' $over 's\.scene'; nothing was written$" "$work.err" ||
    complain "-o - >>s.scene: $(cat "$work.err")"
[ "$before" = "$after" ] || complain "-o - >>s.scene: files changed"

if [ -n "$diff" ]; then
    "$rast" render -q s.scene -o a.png && "$rast" render -q --size 16x16 -o b.png ||
        complain "could not make the PNGs to compare"
    refused "^rast-diff: error: --diff 'a\\.png' $over 'a\\.png'; nothing was written$" /dev/null \
        "$diff" a.png b.png --diff a.png
    refused "^rast-diff: error: --diff '\\./b\\.png' $over 'b\\.png'" /dev/null \
        "$diff" a.png b.png --diff ./b.png
    refused "^rast-diff: error: --diff 'a\\.png' $over 'a\\.png'" /dev/null \
        "$diff" a.png a.png --diff a.png
fi

cd / && [ "$fail" -eq 0 ] && rm -rf "$work" "$work.out" "$work.err"
exit $fail
