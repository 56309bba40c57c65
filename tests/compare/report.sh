# shellcheck shell=bash
# report.sh - read the fields of a rast-diff --json report, or of the ERROR
# report rast_add_image_test leaves (sourced by gallery.sh; plain bash, no
# JSON tool, no processes).
#
# rast-diff prints its report with one top-level key per line, always in the
# same order (docs/rast-diff.md), and every value these scripts need is a
# number, a bare word or a flat list on its key's line. So a field is found
# by its key: the first line holding `"KEY": ` has the value right after it.
# The worst pixels' and clusters' lines come after `counts` and the metrics,
# so the first match is always the top-level one.
#
# report_load FILE reads a report; the other functions then answer from it
# and leave their answer in REPLY (no subshell per field: a gallery of many
# scenes asks for hundreds of them).

# In bash 5.2 an unquoted & in the replacement of ${var//pat/rep} stands for
# the match; these scripts mean a literal &.
shopt -u patsub_replacement 2>/dev/null || true

REPORT_LINES=()

# report_load FILE: read FILE; fails (status 1) when it cannot be read.
report_load() {
    REPORT_LINES=()
    [ -r "$1" ] || return 1
    mapfile -t REPORT_LINES <"$1"
}

# report_line KEY: REPLY = the first line that holds `"KEY": `; status 1 and
# REPLY empty when there is none.
report_line() {
    local l
    REPLY=""
    for l in "${REPORT_LINES[@]}"; do
        if [[ $l == *"\"$1\": "* ]]; then
            REPLY=$l
            return 0
        fi
    done
    return 1
}

# line_field LINE KEY: REPLY = the scalar value of KEY in LINE (a number,
# true, false, null, or a string without its quotes); empty if absent.
line_field() {
    local re="\"$2\": \"?([^]\",} ]*)"
    REPLY=""
    if [[ $1 =~ $re ]]; then
        REPLY=${BASH_REMATCH[1]}
    fi
}

# report_field KEY: REPLY = the value of the first `"KEY": ` in the report.
report_field() {
    report_line "$1" || return 0
    line_field "$REPLY" "$1"
}

# report_reasons: REPLY = the reasons, comma separated (empty on PASS).
report_reasons() {
    report_line reasons || return 0
    local l=${REPLY#*\[}
    l=${l%]*}
    REPLY=${l//\"/}
}

# report_string KEY: REPLY = the string value of the first `"KEY": "..."`,
# its \" and \\ unescaped; empty when KEY is absent or not a string (null).
report_string() {
    local re="\"$1\": \"(([^\"\\\\]|\\\\.)*)\"" s
    report_line "$1" || return 0
    if [[ ! $REPLY =~ $re ]]; then
        REPLY=""
        return 0
    fi
    s=${BASH_REMATCH[1]}
    s=${s//\\\\/$'\001'}
    s=${s//\\\"/\"}
    REPLY=${s//$'\001'/\\}
}

# report_policy: REPLY = the policy the pair was judged under, in short:
# "t 1, r 1, E 1, budget 0 px, window 8 max 0"; "-" when there is none
# (identical files pass before any policy applies).
report_policy() {
    local line budget t r e s k
    if ! report_line policy || [[ $REPLY == *'"policy": null'* ]]; then
        REPLY="-"
        return 0
    fi
    line=$REPLY
    line_field "$line" pixels
    if [ -n "$REPLY" ]; then
        budget="$REPLY px"
    else
        line_field "$line" percent
        budget="$REPLY%"
    fi
    line_field "$line" tolerance; t=$REPLY
    line_field "$line" radius; r=$REPLY
    line_field "$line" edge_threshold; e=$REPLY
    line_field "$line" shift_window; s=$REPLY
    line_field "$line" shift_window_max; k=$REPLY
    REPLY="t $t, r $r, E $e, budget $budget, window $s max $k"
}

# report_details: REPLY = the failing clusters and the worst pixels as
# printed (the lines from "failing_clusters" to the last but the closing
# brace), for whoever reads a failure.
report_details() {
    local l on=0 out=""
    for l in "${REPORT_LINES[@]}"; do
        [[ $l == *'"failing_clusters": '* ]] && on=1
        [ "$on" = 1 ] && [ "$l" != "}" ] && out+="$l"$'\n'
    done
    REPLY=${out%$'\n'}
}
