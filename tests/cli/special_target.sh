#!/usr/bin/env bash
# special_target.sh RAST WORKDIR - `rast render -o` onto a target that is not a
# regular file (here a FIFO, as /dev/null would be) writes the PNG through it
# and leaves the FIFO in place, instead of renaming a new file over it.
set -eu
rast=$1 work=$2
fifo="$work/target.fifo"
rm -f "$fifo" "$work/through-fifo.png"
mkfifo "$fifo"
cat "$fifo" >"$work/through-fifo.png" &
reader=$!
"$rast" render -q --size 32x32 -o "$fifo"
if [ ! -p "$fifo" ]; then
    kill "$reader" 2>/dev/null
    echo "FAIL: the FIFO was replaced by a file"
    exit 1
fi
wait "$reader"
head -c 8 "$work/through-fifo.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" ||
    { echo "FAIL: no PNG came through the FIFO"; exit 1; }
rm -f "$fifo"
