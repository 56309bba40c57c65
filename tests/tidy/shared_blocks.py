#!/usr/bin/env python3
"""Report blocks of code that two files of a tree share.

A block is WINDOW consecutive significant lines: comments, blank lines,
preprocessor lines (a file's includes and guards, and macro tables such as
two SIMD kernels' intrinsics) and lines of fewer than three tokens (a brace,
an enumerator, `break;`) are left out, and so are the lines of the form
every cmocka test has: a test's opening (`static void NAME(void **state)`,
`(void)state;`), and the registration table and main
(`cmocka_unit_test(NAME),`, the table's opening, `cmocka_run_group_tests`). Two blocks are the
same when their lines are the same after whitespace is dropped (--exact), or
by default when they have the same shape: every identifier is replaced by
one name, so that a copy with its variables renamed still matches.
Keywords, operators, numbers and strings stay as they are: two checks of
different values are not a copy.

Exit status: 0 when no two files share a block, 1 when some do (each is
printed with both places), 2 on a usage error.
"""
import argparse
import os
import re
import sys

KEYWORDS = {
    "auto", "break", "case", "char", "const", "continue", "default", "do", "double", "else",
    "enum", "extern", "float", "for", "goto", "if", "inline", "int", "long", "register",
    "restrict", "return", "short", "signed", "sizeof", "static", "struct", "switch", "typedef",
    "union", "unsigned", "void", "volatile", "while", "bool", "true", "false", "NULL",
}
REGISTRATION = re.compile(
    r"(cmocka_unit_test\w*\(.*\),?|const struct CMUnitTest \w+\[\] = \{"
    r"|return cmocka_run_group_tests\(.*\);|int main\(void\)"
    r"|static void \w+\(void \*\*state\)|\(void\)state;)$")
TOKEN = re.compile(r'"(?:\\.|[^"\\])*"|\'(?:\\.|[^\'\\])*\'|[A-Za-z_]\w*|\d[\w.]*|\S')


def strip_comments(text):
    """The text with /* */ and // comments blanked, line breaks kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            i = j
        elif text[i] in "\"'":
            m = TOKEN.match(text, i)
            out.append(m.group(0))
            i = m.end()
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def normalise(line, exact):
    tokens = TOKEN.findall(line)
    if exact:
        return " ".join(tokens)
    shaped = []
    for t in tokens:
        if re.match(r"[A-Za-z_]", t) and t not in KEYWORDS:
            shaped.append("ID")
        else:
            shaped.append(t)
    return " ".join(shaped)


def significant_lines(path, exact):
    with open(path, encoding="utf-8", errors="replace") as f:
        text = strip_comments(f.read())
    lines = []
    for number, raw in enumerate(text.split("\n"), 1):
        s = raw.strip()
        if not s or s.startswith("#") or len(TOKEN.findall(s)) < 3 or REGISTRATION.match(s):
            continue
        lines.append((number, normalise(s, exact)))
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("roots", nargs="+", help="folders (or files) to read: *.c and *.h")
    ap.add_argument("--window", type=int, default=6, help="lines in a block (default 6)")
    ap.add_argument("--exact", action="store_true", help="match lines as written, not by shape")
    args = ap.parse_args()
    if args.window < 2:
        ap.error("--window must be at least 2")
    files = []
    for root in args.roots:
        if os.path.isfile(root):
            files.append(root)
            continue
        if not os.path.isdir(root):
            ap.error(f"{root}: no such file or folder")
        for d, _, names in os.walk(root):
            files += [os.path.join(d, n) for n in names if n.endswith((".c", ".h"))]
    seen = {}
    shared = []
    for path in sorted(files):
        lines = significant_lines(path, args.exact)
        for k in range(len(lines) - args.window + 1):
            key = tuple(text for _, text in lines[k:k + args.window])
            place = (path, lines[k][0], lines[k + args.window - 1][0])
            first = seen.setdefault(key, place)
            if first[0] != path:
                shared.append((first, place))
    # One report per pair of regions: overlapping windows of one copy merge.
    reported = []
    for a, b in shared:
        last = reported[-1] if reported else None
        if last and last[0][0] == a[0] and last[1][0] == b[0] and b[1] <= last[1][2] + 1:
            reported[-1] = ((a[0], last[0][1], max(last[0][2], a[2])),
                            (b[0], last[1][1], max(last[1][2], b[2])))
        else:
            reported.append((a, b))
    for a, b in reported:
        print(f"{b[0]}:{b[1]}-{b[2]} repeats {a[0]}:{a[1]}-{a[2]}")
    return 1 if reported else 0


if __name__ == "__main__":
    sys.exit(main())
