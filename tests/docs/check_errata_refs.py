#!/usr/bin/env python3
"""The tree's citations of the errata, checked against docs/errata.md.

Usage: check_errata_refs.py SOURCE_DIR
       check_errata_refs.py --self-test

docs/errata.md holds one level-3 heading per entry, and the heading is the
entry's name (`### ch3-clip-ex`), which is also its anchor. Every file of
the tree must cite an entry as `errata.md#NAME` (usually
`docs/errata.md#NAME`; `#NAME` alone inside docs/errata.md), and NAME must
be one of those headings. Two other ways of citing are errors, since they
lead nowhere in the tree: the name of an errata file kept outside it (the
upper-case word, or any path ending in it), and a numbered "errata §N".

Each problem is one line, FILE:LINE:COLUMN: error: ..., and the exit
status is 1 when there is any.
"""
import os
import re
import subprocess
import sys
import tempfile

ERRATA_DOC = "docs/errata.md"
# Built from pieces so that this file does not cite anything itself.
OUTSIDE_NAME = re.compile(r"\b" + "ERR" + "ATA" + r"\b")
NUMBERED = re.compile(r"\berr" + r"ata\s*§", re.IGNORECASE)
# Any path naming an errata file; only docs/errata.md (or errata.md beside
# it in docs/) is the project's.
PATH = re.compile(r"([\w./-]*)" + "err" + r"ata\.md")
PATH_OK = {"", "docs/", "./docs/", "../docs/", "./", "../../docs/"}
CITATION = re.compile(r"err" + r"ata\.md#([^\s)\]`'\"<>,;]*)")
LOCAL_LINK = re.compile(r"\]\(#([^)\s]*)\)")
ENTRY = re.compile(r"^###\s+(\S.*?)\s*$")
NAME = re.compile(r"^[a-z0-9]+(-[a-z0-9]+)*$")
SKIP_DIRS = {".git", ".cache", "out"}


def tree_files(root):
    """The tree's files: git's tracked and untracked-but-not-ignored files
    in a checkout, else every file outside build folders."""
    try:
        out = subprocess.run(
            ["git", "-C", root, "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
            check=True, capture_output=True).stdout
        names = [n for n in out.decode("utf-8", "replace").split("\0") if n]
        if names:
            return sorted(n for n in set(names) if os.path.isfile(os.path.join(root, n)))
    except (OSError, subprocess.CalledProcessError):
        pass
    found = []
    for folder, dirs, files in os.walk(root):
        rel = os.path.relpath(folder, root)
        dirs[:] = [d for d in dirs
                   if d not in SKIP_DIRS and not (rel == "." and d.startswith("build"))]
        for f in files:
            found.append(os.path.normpath(os.path.join(rel, f)))
    return sorted(found)


def read_text(path):
    """The file as text, or None for a binary file."""
    with open(path, "rb") as f:
        data = f.read()
    if b"\0" in data:
        return None
    return data.decode("utf-8", "replace")


def entries(text, errors):
    """The entry names of docs/errata.md; malformed or repeated headings
    are errors."""
    names = {}
    for n, line in enumerate(text.splitlines(), 1):
        m = ENTRY.match(line)
        if not m:
            continue
        name = m.group(1)
        where = f"{ERRATA_DOC}:{n}:5"
        if not NAME.match(name):
            errors.append(f"{where}: error: entry heading '{name}' is not a bare name "
                          "(lower-case letters, digits and single hyphens)")
        elif name in names:
            errors.append(f"{where}: error: entry '{name}' repeats the heading of "
                          f"line {names[name]}")
        else:
            names[name] = n
    return names


def check_file(rel, text, names, errors):
    own = rel == ERRATA_DOC
    if not own and "rrata" not in text.lower():
        return  # every pattern above contains it; most files are skipped here
    for n, line in enumerate(text.splitlines(), 1):
        for m in OUTSIDE_NAME.finditer(line):
            errors.append(f"{rel}:{n}:{m.start() + 1}: error: cites an errata file "
                          f"outside the tree; cite {ERRATA_DOC}#ENTRY")
        for m in PATH.finditer(line):
            if m.group(1) not in PATH_OK:
                errors.append(f"{rel}:{n}:{m.start() + 1}: error: '{m.group(0)}' is not "
                              f"{ERRATA_DOC}")
        for m in NUMBERED.finditer(line):
            errors.append(f"{rel}:{n}:{m.start() + 1}: error: a numbered errata "
                          f"reference; cite {ERRATA_DOC}#ENTRY")
        found = [(m, m.group(1)) for m in CITATION.finditer(line)]
        if own:
            found += [(m, m.group(1)) for m in LOCAL_LINK.finditer(line)]
        for m, name in found:
            name = name.rstrip(".")
            if name not in names:
                errors.append(f"{rel}:{n}:{m.start() + 1}: error: '{name}' is no entry "
                              f"of {ERRATA_DOC}")


def check(root):
    errors = []
    doc = os.path.join(root, ERRATA_DOC)
    if os.path.isfile(doc):
        names = entries(read_text(doc) or "", errors)
        if not names:
            errors.append(f"{ERRATA_DOC}:1:1: error: no entry headings ('### name')")
    else:
        errors.append(f"{ERRATA_DOC}:1:1: error: missing")
        names = {}
    for rel in tree_files(root):
        if os.path.abspath(os.path.join(root, rel)) == os.path.abspath(__file__):
            continue
        text = read_text(os.path.join(root, rel))
        if text is not None:
            check_file(rel, text, names, errors)
    return errors


def self_test():
    """Each kind of fault, once, in a small tree: each must be reported."""
    cases = {
        "good": ("see docs/errata.md#a-b and errata.md#c.", 0),
        "unknown entry": ("see docs/errata.md#nope", 1),
        "outside file": ("see shared/notes/" + "ERR" + "ATA.md", 1),
        "upper-case word": ("a slip (" + "ERR" + "ATA)", 1),
        "numbered": ("errata" + " §3", 1),
        "other path": ("see shared/notes/err" + "ata.md", 1),
    }
    failed = 0
    for label, (body, want) in cases.items():
        with tempfile.TemporaryDirectory() as root:
            os.makedirs(os.path.join(root, "docs"))
            with open(os.path.join(root, ERRATA_DOC), "w", encoding="utf-8") as f:
                f.write("# E\n\n### a-b\n\ntext, see [c](#c)\n\n### c\n")
            with open(os.path.join(root, "x.c"), "w", encoding="utf-8") as f:
                f.write("/* " + body + " */\n")
            got = len(check(root))
        if got != want:
            print(f"self-test '{label}': {got} errors, expected {want}")
            failed += 1
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "docs"))
        with open(os.path.join(root, ERRATA_DOC), "w", encoding="utf-8") as f:
            f.write("### a\n\n### a\n\n### Not A Name\n\nsee [x](#zz)\n")
        got = len(check(root))
    if got != 3:
        print(f"self-test 'bad headings': {got} errors, expected 3")
        failed += 1
    return 1 if failed else 0


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    errors = check(argv[1])
    for e in errors:
        print(e)
    if errors:
        print(f"{len(errors)} errata citation problem(s)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
