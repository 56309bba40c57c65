#!/usr/bin/env bash
# not_regular.sh RAST WORKDIR - only regular files and standard input are read.
#
# A FIFO given as the scene, as an included file or as an OBJ file, a device
# (/dev/zero) and a socket given as the scene: each must be refused at once
# (the command ends within 10 seconds; a FIFO with no writer would block a
# plain open for ever, /dev/zero would be read up to the size limit) with
# one located error, exit 1, nothing on stdout, the existing output
# untouched and nothing else written. Standard input still works from a pipe.
set -u
rast=$1 work=$2/not-regular
rm -rf "$work"
mkdir -p "$work"
fail=0
complain() { echo "FAIL: $*"; fail=1; }

mkfifo "$work/pipe.fifo"
printf 'include "pipe.fifo"\n' >"$work/include-fifo.scene"
printf 'object obj "pipe.fifo"\n' >"$work/obj-fifo.scene"
# Bound by its name inside $work: a socket's whole path may not pass 107
# bytes, and a deep build folder would.
(cd "$work" && python3 -c 'import socket; socket.socket(socket.AF_UNIX).bind("scene.sock")')

# refused SCENE REGEX: the error line must match REGEX.
refused() {
    local out="$work/keep.png"
    printf 'an earlier picture\n' >"$out"
    timeout 10 "$rast" render "$1" -o "$out" --depth-out "$work/depth.png" \
        >"$work/stdout" 2>"$work/stderr"
    local rc=$?
    [ "$rc" -ne 124 ] || complain "$1: still running after 10 s"
    [ "$rc" -eq 1 ] || complain "$1: exit code $rc, expected 1"
    [ "$(wc -l <"$work/stderr")" -eq 1 ] || complain "$1: not one line on stderr"
    grep -Eq -- "$2" "$work/stderr" || complain "$1: the error does not match /$2/"
    [ ! -s "$work/stdout" ] || complain "$1: stdout is not empty"
    [ "$(cat "$out")" = "an earlier picture" ] || complain "$1: $out changed"
    [ ! -e "$work/depth.png" ] || complain "$1: the depth image was written"
    if [ "$fail" -ne 0 ]; then
        echo "--- stderr:"; cat "$work/stderr"
    fi
}

fifo='a FIFO \(named pipe\), not a regular file$'
refused "$work/pipe.fifo" "^$work/pipe\\.fifo:1:1: error: cannot read scene file: $fifo"
refused "$work/include-fifo.scene" \
    "^$work/include-fifo\\.scene:1:1: error: cannot read included file '$work/pipe\\.fifo': $fifo"
refused "$work/obj-fifo.scene" \
    "^$work/obj-fifo\\.scene:1:1: error: cannot read OBJ file '$work/pipe\\.fifo': $fifo"
refused /dev/zero '^/dev/zero:1:1: error: cannot read scene file: a device, not a regular file$'
refused "$work/scene.sock" \
    "^$work/scene\\.sock:1:1: error: cannot read scene file: a socket, not a regular file$"

# Standard input from a pipe is still read.
printf 'size 8 8\nobject cube\n' | timeout 10 "$rast" render -q - -o "$work/piped.png" ||
    complain "a scene piped to standard input was not rendered"
[ -s "$work/piped.png" ] || complain "no picture from the piped scene"

left=$(ls -A "$work" | grep -Evx 'pipe\.fifo|include-fifo\.scene|obj-fifo\.scene|scene\.sock|keep\.png|piped\.png|stdout|stderr')
[ -z "$left" ] || complain "left behind in $work: $left"
[ "$fail" -eq 0 ] && rm -rf "$work"
exit $fail
