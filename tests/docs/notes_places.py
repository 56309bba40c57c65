"""The numbered worked examples and tutorial exercises of the notes, read
from the notes' text (used by check_maths_commands.py).

A place is named as docs/maths.md names it: "ch2 §2.7 example 1" (a numbered
example in a section), "ch2 §2.6 example" (a section's only example),
"ch5 example 4" (an example before the chapter's first section),
"ch4 §4.9 example (2)" (the second one-example block of a section),
"ch2 tutorial 4", "ch4 §4.6 exercise", "appA §A.2 example".

The notes' text marks them so: a line "Chapter N" or "Appendix A" opens a
chapter (the table of contents before "Chapter 1" is skipped); a line
"N.M Title" or "A.N Title" a section; a line "Example", "Examples" or
"Example From ..." opens a block of examples, whose items are the lines
"K. ..." (or "- K. ...") up to the next section, block or tutorial; a line
"Tutorial Exercises - ..." opens the chapter's exercises, numbered "K. ..."
up to "Answers"; a line "Exercise: ..." is a section's one exercise.
"""
import re

SECTION = re.compile(r"^((?:\d+\.\d+(?:\.\d+)*)|(?:A\.\d+)) \S")
ITEM = re.compile(r"^(?:- )?(\d+)\.(?:\s|$)")


def places(text):
    out = []
    chapter, section, mode, items, block_at = None, None, None, set(), None
    started = False

    def close_block():
        nonlocal items, mode
        if mode == "examples":
            where = f"§{section} " if section else ""
            if items:
                out.extend(f"{chapter} {where}example {k}" for k in sorted(items))
            else:
                name = f"{chapter} {where}example"
                # a second one-example block in the same section: "example (2)"
                out.append(name if name not in out else f"{name} (2)")
        elif mode == "tutorial":
            out.extend(f"{chapter} tutorial {k}" for k in sorted(items))
        mode, items = None, set()

    for line in text.splitlines():
        line = line.rstrip()
        m = re.match(r"^Chapter (\d+)$", line)
        if m or line == "Appendix A":
            started = True
            close_block()
            chapter = f"ch{m.group(1)}" if m else "appA"
            section = None
            continue
        if not started:
            continue
        if SECTION.match(line):
            close_block()
            section = SECTION.match(line).group(1)
            continue
        if line in ("Example", "Examples") or line.startswith("Example From"):
            close_block()
            mode = "examples"
            continue
        if line.startswith("Tutorial Exercises"):
            close_block()
            mode = "tutorial"
            continue
        if line == "Answers" and mode == "tutorial":
            close_block()
            continue
        if line.startswith("Exercise:"):
            out.append(f"{chapter} §{section} exercise")
            continue
        m = ITEM.match(line)
        if m and mode is not None:
            items.add(int(m.group(1)))
    close_block()
    return out


if __name__ == "__main__":
    import sys
    with open(sys.argv[1], encoding="utf-8") as f:
        for p in places(f.read()):
            print(p)
