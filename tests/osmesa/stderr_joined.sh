#!/usr/bin/env bash
# stderr_joined.sh COMMAND [ARG...] - run COMMAND with its standard error
# joined into one line (newlines become spaces), for patterns that must
# match across lines. The exit code is COMMAND's.
set -u
tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
"$@" 2>"$tmp"
rc=$?
tr '\n' ' ' <"$tmp" >&2
exit $rc
