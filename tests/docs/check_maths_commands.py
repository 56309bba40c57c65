#!/usr/bin/env python3
"""docs/maths.md, "Every example and exercise, by command": run every
command and check the notes' answer against what it prints, and check that
every numbered example and exercise of the chapters it claims is listed.

    check_maths_commands.py SOURCE_DIR NOTES RAST   check the docs (NOTES "-":
                                                    the notes' text is not at
                                                    hand, the list is not checked)
    check_maths_commands.py --self-test             check the checker

A row is `| notes place | command | answer |`. The command is `rast ...` in
backticks (run with RAST for rast), or *proof*. Every number of the answer,
outside "double quotes", `phrases` and links, must be within 1e-4 of a
number the command prints, or within half a unit of its last digit when it
has fewer than four decimals; each `phrase` of the answer must be printed
word for word (a word answer: `projection possible`). The chapters checked for completeness are those of the
line "Chapters reproduced: 2, 5, 6, appendix A."
"""
import os
import re
import shlex
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import notes_places  # noqa: E402

SECTION = "## Every example and exercise, by command"
# A number of an answer: alone between blanks, brackets, commas, '=' or '±',
# so that 3i, a1, √7 and /9 are not taken for numbers.
ANSWER_NUMBER = re.compile(r"(?<![^\s(,;=±])-?\d+(?:\.\d+)?(?![^\s),;])")
OUTPUT_NUMBER = re.compile(r"-?\d+(?:\.\d+)?(?:e[-+]?\d+)?")
# "0.9659 - 0.2588i": a term's sign printed apart from its number.
OUTPUT_SIGNED = re.compile(r"(?<=\s)-\s(\d+(?:\.\d+)?)")


def rows(markdown):
    if SECTION not in markdown:
        raise SystemExit(f"docs/maths.md has no section '{SECTION}'")
    part = markdown.split(SECTION, 1)[1].split("\n## ", 1)[0]
    out = []
    for line in part.splitlines():
        inner = line.strip()[1:-1] if line.startswith("|") else ""
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", inner)] if inner else []
        if len(cells) != 3 or cells[0] in ("notes", "---") or set(cells[0]) <= {"-"}:
            continue
        out.append(tuple(cells))
    return part, out


def claimed_chapters(part):
    m = re.search(r"^Chapters reproduced: ([^.\n]*)\.", part, re.M)
    if not m:
        raise SystemExit("no line 'Chapters reproduced: ...' in the section")
    names = []
    for word in re.split(r",\s*", m.group(1)):
        names.append("appA" if word.strip() == "appendix A" else f"ch{word.strip()}")
    return names


def answer_numbers(text):
    text = re.sub(r"\[[^\]]*\]\([^)]*\)", " ", text)  # links
    text = re.sub(r'"[^"]*"', " ", text)  # the notes' symbolic forms
    text = re.sub(r"`[^`]*`", " ", text)  # phrases, checked as words
    text = text.replace("\\|", " ")
    return ANSWER_NUMBER.findall(text)


def tolerance(number):
    decimals = len(number.split(".")[1]) if "." in number else 4
    return max(1e-4, 0.5 * 10 ** -decimals + 1e-12) if decimals < 4 else 1e-4


def output_numbers(text):
    values = [float(v) for v in OUTPUT_NUMBER.findall(text)]
    values += [-float(v) for v in OUTPUT_SIGNED.findall(text)]
    return values


def check_row(rast, place, command, answer):
    if command == "*proof*":
        return []
    m = re.fullmatch(r"`(rast [^`]*)`", command)
    if not m:
        return [f"{place}: the command must be `rast ...` or *proof*, not {command}"]
    argv = shlex.split(m.group(1))
    argv[0] = rast
    run = subprocess.run(argv, capture_output=True, text=True)
    if run.returncode != 0:
        return [f"{place}: {m.group(1)} exited {run.returncode}: {run.stderr.strip()}"]
    got = output_numbers(run.stdout)
    wanted = answer_numbers(answer)
    phrases = re.findall(r"`([^`]+)`", answer)
    if not wanted and not phrases:
        return [f"{place}: the answer has no number or `phrase` to check"]
    missing = [w for w in wanted if not any(abs(g - float(w)) <= tolerance(w) for g in got)]
    missing += [f"`{p}`" for p in phrases if not re.search(rf"(?<!\w){re.escape(p)}", run.stdout)]
    return [f"{place}: {m.group(1)} does not print {', '.join(missing)}"] if missing else []


def listed(place, names):
    pattern = re.compile(re.escape(place) + r"(?:$|[ (])")
    return any(pattern.match(n) for n in names)


def check(source, notes, rast):
    with open(os.path.join(source, "docs", "maths.md"), encoding="utf-8") as f:
        part, table = rows(f.read())
    places = []
    if notes != "-":
        with open(notes, encoding="utf-8") as f:
            places = notes_places.places(f.read())
    else:
        print("the notes' text was not given: the list of places is not checked")
    errors = []
    for place, command, answer in table:
        errors += check_row(rast, place, command, answer)
    names = [r[0] for r in table]
    for chapter in claimed_chapters(part):
        errors += [f"{p}: not listed" for p in places
                   if p.split(" ")[0] == chapter and not listed(p, names)]
    for e in errors:
        print("FAIL:", e)
    print(f"{len(table)} rows, {len(errors)} problems")
    return 1 if errors else 0


def self_test():
    assert answer_numbers("(2, -1, 3); 3i + k; √7 = 2.6458; \"(2 + i)/9\" = 0.2222") == [
        "2", "-1", "3", "2.6458", "0.2222"], answer_numbers("(2, -1, 3); 3i; √7 = 2.6458")
    assert answer_numbers("[errata](errata.md#ch2-tut3) 0.5") == ["0.5"]
    assert tolerance("0.71") == 0.005 + 1e-12 and tolerance("5.2224") == 1e-4
    assert tolerance("7") == 1e-4
    assert -0.2588 in output_numbers("q = 0.9659 - 0.2588i + 0j")
    assert listed("ch2 tutorial 1", ["ch2 tutorial 1(a)"])
    assert not listed("ch2 tutorial 1", ["ch2 tutorial 13"])
    text = "Chapter 2\n2.7 Reflection\nExamples\n\n1. one\nSolution\n2. two\n" \
           "Tutorial Exercises - X\n1. a\n2. b\nAnswers\n1. x\n"
    assert notes_places.places(text) == ["ch2 §2.7 example 1", "ch2 §2.7 example 2",
                                         "ch2 tutorial 1", "ch2 tutorial 2"], notes_places.places(text)
    print("self-test passed")
    return 0


if __name__ == "__main__":
    if sys.argv[1:] == ["--self-test"]:
        sys.exit(self_test())
    if len(sys.argv) != 4:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    sys.exit(check(*sys.argv[1:]))
