#!/usr/bin/env bash
# through_link.sh RAST WORKDIR - `rast render -o LINK` where LINK is a
# symbolic link writes through it, as cp does: the file it leads to gets the
# picture and the link stays a link. A link that leads nowhere is refused
# with one error, exit 1, and nothing is created.
set -u
rast=$1 work=$2/through-link
rm -rf "$work"
mkdir -p "$work/pictures"
fail=0
complain() { echo "FAIL: $*"; fail=1; }
printf 'an earlier picture\n' >"$work/pictures/real.png"
ln -s pictures/real.png "$work/latest.png"
ln -s pictures/none/x.png "$work/dangling.png"

"$rast" render -q --size 8x8 -o "$work/latest.png" || complain "render through the link failed"
[ -L "$work/latest.png" ] || complain "the link was replaced by a file"
[ "$(readlink "$work/latest.png")" = pictures/real.png ] || complain "the link changed"
head -c 8 "$work/pictures/real.png" | od -An -tx1 | grep -q "89 50 4e 47 0d 0a 1a 0a" ||
    complain "the file the link leads to holds no PNG"
[ "$(ls -A "$work/pictures")" = real.png ] || complain "left in pictures/: $(ls -A "$work/pictures")"

"$rast" render -q --size 8x8 -o "$work/dangling.png" 2>"$work.err"
rc=$?
[ "$rc" -eq 1 ] || complain "dangling link: exit $rc, expected 1"
grep -Eq "^$work/dangling\\.png: error: cannot write through the symbolic link: No such file or directory$" \
    "$work.err" || complain "dangling link: $(cat "$work.err")"
[ "$(wc -l <"$work.err")" -eq 1 ] || complain "dangling link: not one line on stderr"
[ ! -e "$work/pictures/none" ] || complain "dangling link: something was created"
[ "$(ls -A "$work" | tr '\n' ' ')" = "dangling.png latest.png pictures " ] ||
    complain "left in $work: $(ls -A "$work")"
[ "$fail" -eq 0 ] && rm -rf "$work" "$work.err"
exit $fail
