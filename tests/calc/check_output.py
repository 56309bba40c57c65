#!/usr/bin/env python3
"""Run a command and compare its standard output with an expected file, exactly.

    check_output.py EXPECTED [--from RE --to RE] -- COMMAND [ARG...]

With --from and --to only the lines from the first one matching --from up to
(not including) the next one matching --to are compared, so that a test of
one part of a long output (the factor block of `rast render --trace`) does not
depend on the rest. The command must exit 0. On a difference the expected and
actual text are shown as a unified diff.
"""
import difflib
import re
import subprocess
import sys


def section(text, start, stop):
    lines = text.splitlines(keepends=True)
    out, inside = [], False
    for line in lines:
        if not inside and re.search(start, line):
            inside = True
        elif inside and re.search(stop, line):
            break
        if inside:
            out.append(line)
    return "".join(out)


def main(argv):
    if "--" not in argv:
        print(__doc__, file=sys.stderr)
        return 2
    cut = argv.index("--")
    opts, cmd = argv[:cut], argv[cut + 1:]
    expected_path, start, stop = opts[0], None, None
    if "--from" in opts:
        start = opts[opts.index("--from") + 1]
        stop = opts[opts.index("--to") + 1]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        print(f"FAIL: exit code {run.returncode}\n{run.stderr}")
        return 1
    got = run.stdout if start is None else section(run.stdout, start, stop)
    with open(expected_path, encoding="utf-8") as f:
        want = f.read()
    if got != want:
        sys.stdout.writelines(difflib.unified_diff(want.splitlines(True), got.splitlines(True),
                                                   "expected", "actual"))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
