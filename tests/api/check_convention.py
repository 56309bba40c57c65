#!/usr/bin/env python3
"""Check the public maths headers against the convention of docs/api.md.

Reads the declarations of include/rast/{vec,mat,viewing2d,clip2d,transform,
projection,complex,quaternion}.h and checks, for every function:

  1. its name is rast_<type>_... and its first argument is that <type> (the
     value it acts on), or it builds a <type> (returns one or fills one), or
     its name is one of the operations listed below;
  2. outputs (non-const pointers and arrays) come last; only the size_t
     count or capacity of an output buffer may follow one;
  3. angles are named for what they are (angle_deg, half_angle_deg,
     omega_deg_per_s, ...; never plain "degrees" or "radians"), and every
     function with an angle in degrees has a _rad twin with the same
     arguments in radians, and the other way round;

and for every struct a caller builds, that it has a constructor rast_<type>_make.
Prints each break as FILE: function: what is wrong, and exits 1 if any.
"""
import os
import re
import sys

HEADERS = ["vec", "mat", "viewing2d", "clip2d", "transform", "projection", "complex",
           "quaternion"]

# Functions named after an operation of the notes rather than a type: what
# defines the operation comes first (the window, the centre and the plane).
OPERATIONS = {"clip2d", "shield2d", "project", "projection", "clip_cube"}
# Plain conversions with no object.
FREE = {"rast_deg_to_rad", "rast_rad_to_deg"}
# Structs only ever filled in by the library, never built by a caller.
OUTPUT_ONLY = {"rast_projection_check", "rast_rotated_window_stages"}


def strip(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    text = re.sub(r"//[^\n]*", " ", text)
    return "\n".join(l for l in text.splitlines() if not l.lstrip().startswith("#"))


def parse_param(p):
    p = " ".join(p.split())
    m = re.match(r"^(const\s+)?([\w ]+?)\s*(\*?)\s*(\w+)\s*(\[\w*\])?$", p)
    if not m:
        return None
    const, typ, ptr, name, arr = m.groups()
    return {"const": bool(const), "type": typ.strip(), "ptr": bool(ptr), "name": name,
            "array": bool(arr), "output": bool((ptr or arr) and not const)}


def declarations(path):
    text = strip(open(path, encoding="utf-8").read())
    structs = set(re.findall(r"typedef\s+struct\s+\w+\s*\{[^}]*\}\s*(\w+)\s*;", text))
    text = re.sub(r"typedef\s+struct\s+\w+\s*\{[^}]*\}\s*\w+\s*;", " ", text)
    text = re.sub(r"typedef\s+enum\s+\w+\s*\{[^}]*\}\s*\w+\s*;", " ", text)
    funcs = []
    for m in re.finditer(r"([\w \*]+?)\b(rast_\w+)\s*\(([^;{()]*)\)\s*;", text):
        ret = " ".join(m.group(1).split())
        params = [] if m.group(3).strip() in ("", "void") else \
            [parse_param(p) for p in m.group(3).split(",")]
        funcs.append({"ret": ret, "name": m.group(2), "params": params})
    return structs, funcs


def twin_of(name):
    """The radian twin's name: NAME_rad, or for the polar form's own
    functions rast_quat_polar_rad_... beside rast_quat_polar_...."""
    if name.startswith("rast_quat_polar_"):
        return "rast_quat_polar_rad_" + name[len("rast_quat_polar_"):]
    return name + "_rad"


def main(root):
    problems = []
    structs, funcs, where = set(), {}, {}
    for h in HEADERS:
        path = os.path.join(root, "include", "rast", h + ".h")
        s, fs = declarations(path)
        structs |= s
        for f in fs:
            funcs[f["name"]] = f
            where[f["name"]] = "include/rast/%s.h" % h

    def bad(name, what):
        problems.append("%s: %s: %s" % (where.get(name, "?"), name, what))

    types = sorted(structs, key=len, reverse=True)
    for name, f in funcs.items():
        ps = f["params"]
        if any(p is None for p in ps):
            bad(name, "cannot read its parameters")
            continue
        # 1. the object first
        if name not in FREE:
            typ = next((t for t in types if name.startswith(t + "_")), None)
            op = next((o for o in OPERATIONS if name.startswith("rast_" + o + "_")
                       or name == "rast_" + o), None)
            if typ:
                first = ps[0]["type"] if ps else None
                builds = f["ret"].endswith(typ) or any(p["output"] and p["type"] == typ
                                                       for p in ps)
                if first != typ and not builds:
                    bad(name, "named after %s but neither takes one first nor builds one" % typ)
            elif not op:
                bad(name, "its name starts with no type and no listed operation")
        # 2. outputs last
        seen_output = False
        for p in ps:
            if p["output"]:
                seen_output = True
            elif seen_output and p["type"] != "size_t":
                bad(name, "input '%s' after an output" % p["name"])
        # 3. angles named for what they are, and twins
        for p in ps:
            if p["name"] in ("degrees", "radians") or re.search(r"(^|_)(degrees|radians)$",
                                                                 p["name"]):
                bad(name, "angle parameter '%s' should say what the angle is" % p["name"])
        if name in FREE:
            continue
        takes_deg = any(re.search(r"_deg(_|$)", p["name"]) for p in ps) or \
            any(p["type"] == "rast_quat_polar" for p in ps)
        takes_rad = any(re.search(r"_rad(_|$)", p["name"]) for p in ps) or \
            any(p["type"] == "rast_quat_polar_rad" for p in ps)
        twin_name = twin_of(name)
        if takes_deg and twin_name not in funcs:
            bad(name, "takes or gives an angle in degrees but has no %s" % twin_name)
        if takes_deg and twin_name in funcs:
            twin = funcs[twin_name]["params"]
            want = [(p["type"].replace("rast_quat_polar", "rast_quat_polar_rad"),
                     re.sub(r"_deg(_|$)", r"_rad\1", p["name"])) for p in ps]
            got = [(p["type"], p["name"]) for p in twin] if all(twin) else None
            if got != want:
                bad(twin_name, "is not %s with radians for degrees" % name)
        if takes_rad and not any(twin_of(n) == name for n in funcs):
            bad(name, "takes or gives radians but has no degree form")
    # constructors
    for s in sorted(structs - OUTPUT_ONLY):
        if s + "_make" not in funcs:
            problems.append("%s: no constructor %s_make" % (s, s))
    for p in problems:
        print(p)
    print("%d functions, %d structs checked: %d problem(s)" % (len(funcs), len(structs),
                                                                len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else
                  os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")))
