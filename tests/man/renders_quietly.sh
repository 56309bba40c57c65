# renders_quietly.sh - sourced by the manual-page checks (tests/man).
#
#   renders_quietly PAGE   true when PAGE renders with groff's every warning
#                          on (-ww) and groff says nothing; else prints the
#                          warnings after a FAIL line and is false
renders_quietly() {
    local warnings
    warnings=$(groff -ww -z -man -Tutf8 "$1" 2>&1)
    [ -z "$warnings" ] && return 0
    echo "FAIL: groff warns about $1:"
    echo "$warnings"
    return 1
}
