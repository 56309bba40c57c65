#!/usr/bin/env bash
# corpus.sh RAST WORK TABLE - render every OBJ file of Debian's
# assimp-testmodels and glmark2-data through `rast render` and check each
# against the outcome TABLE (corpus.txt) lists for it: a picture, or an
# error located in that file. A file of those packages that the table does
# not list fails, and so does a listed file that is missing. Exits 77
# (skipped) when neither package is installed.
set -u
rast=$1 work=$2 table=$3
dirs=(/usr/share/assimp/models /usr/share/glmark2/models)
if [ ! -d "${dirs[0]}" ] && [ ! -d "${dirs[1]}" ]; then
    echo "skipped: install assimp-testmodels and glmark2-data (tools/quickstart.sh test does)"
    exit 77
fi
mkdir -p "$work"
failed=0 checked=0
fail() {
    echo "FAIL $1: $2"
    failed=$((failed + 1))
}

declare -A listed
while IFS=$'\t' read -r path expect; do
    case $path in '#'* | '') continue ;; esac
    listed[$path]=1
    if [ ! -f "$path" ]; then
        fail "$path" "listed but missing"
        continue
    fi
    scene=$work/one.scene out=$work/one.png
    rm -f "$out"
    printf 'object obj "%s"\n' "$path" >"$scene"
    "$rast" render "$scene" -o "$out" --size 64x64 2>"$work/stderr"
    rc=$? first=$(head -n 1 "$work/stderr")
    checked=$((checked + 1))
    if [ "$expect" = ok ]; then
        [ $rc -eq 0 ] && [ -s "$out" ] || fail "$path" "exit $rc, want a picture: $first"
        continue
    fi
    where=${expect#error } where=${where%% *} text=${expect#error * }
    if [ $rc -ne 1 ] || [ -e "$out" ]; then
        fail "$path" "exit $rc (want 1 and nothing written): $first"
    elif [[ $first != "$path:$where: error: "* ]] || [[ $first != *"$text"* ]]; then
        fail "$path" "got '$first', want '$path:$where: error: ...$text...'"
    elif ! grep -qx "  included from $scene:1:1" "$work/stderr"; then
        fail "$path" "the message does not name the scene that read it"
    fi
done <"$table"

while IFS= read -r path; do
    [ -n "${listed[$path]:-}" ] || fail "$path" "not listed in $table: add its outcome"
done < <(find "${dirs[@]}" -iname '*.obj' -type f 2>/dev/null | sort)

echo "$checked OBJ files checked, $failed failed"
[ $failed -eq 0 ]
