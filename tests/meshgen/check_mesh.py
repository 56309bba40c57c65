#!/usr/bin/env python3
"""check_mesh.py - checks what tools/meshgen/meshgen.c promises of its output.

    check_mesh.py soup FILE COUNT AREA WIDTH HEIGHT
    check_mesh.py lines FILE COUNT LENGTH WIDTH HEIGHT
    check_mesh.py clipped FILE COUNT WIDTH HEIGHT

Prints the first broken promise and exits 1, or exits 0.
"""
import sys

PALETTE = {(1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 0), (1, 0, 1), (0, 1, 1), (1, 1, 1)}


def fail(msg):
    print("check_mesh: " + msg)
    sys.exit(1)


def tie_distance(v):
    """Distance from the nearest odd multiple of 1/512."""
    u = v * 512.0
    tie = 2.0 * (u // 2.0) + 1.0
    return abs(u - tie) / 512.0


def colour(words):
    c = tuple(int(w) for w in words)
    if c not in PALETTE:
        fail("colour %s is not in the palette" % (c,))


def obj_triangles(path):
    """The triangles of an OBJ written as v v v f -3 -2 -1."""
    tris, pending = [], []
    for line in open(path):
        w = line.split()
        if not w or w[0] == "#":
            continue
        if w[0] == "v":
            colour(w[4:7])
            pending.append(tuple(float(x) for x in w[1:4]))
        elif w[0] == "f":
            if w[1:] != ["-3", "-2", "-1"] or len(pending) != 3:
                fail("a face is not the three vertices above it: %s" % line.strip())
            tris.append(pending)
            pending = []
    return tris


def check_levels(levels, count):
    if sorted(levels) != list(range(count)):
        fail("the depth levels are not 0 to %d, each once" % (count - 1))


def inside(x, y, width, height):
    if x != int(x) or y != int(y) or not (1 <= x <= width - 1 and 1 <= y <= height - 1):
        fail("corner (%g, %g) is not a whole pixel inside the image" % (x, y))


def soup(path, count, area, width, height):
    tris = obj_triangles(path)
    if len(tris) != count:
        fail("%d triangles, not %d" % (len(tris), count))
    levels = []
    for t in tris:
        for x, y, _ in t:
            inside(x, y, width, height)
        (ax, ay, az), (bx, by, bz), (cx, cy, cz) = t
        a = abs((bx - ax) * (cy - ay) - (cx - ax) * (by - ay)) / 2.0
        if abs(a - area) > 0.1 * area:
            fail("a triangle of %g pixels, more than 10 %% off %g" % (a, area))
        if not az == bz == cz:
            fail("a triangle's corners have different depth levels")
        levels.append(int(az))
    check_levels(levels, count)


def lines(path, count, length, width, height):
    ends = []
    for line in open(path):
        w = line.split()
        if w and w[0] == "vertex":
            colour(w[4:7])
            ends.append(tuple(float(x) for x in w[1:4]))
    if len(ends) != 2 * count:
        fail("%d ends, not %d" % (len(ends), 2 * count))
    levels = []
    for (ax, ay, az), (bx, by, bz) in zip(ends[0::2], ends[1::2]):
        inside(ax, ay, width, height)
        inside(bx, by, width, height)
        d = ((bx - ax) ** 2 + (by - ay) ** 2) ** 0.5
        if d == 0 or d < 0.5 * length - 1.5 or d > 1.5 * length + 1.5:
            fail("a segment of %g pixels (asked for about %g)" % (d, length))
        if az != bz:
            fail("a segment's ends have different depth levels")
        levels.append(int(az))
    check_levels(levels, count)


NEAR, FAR = 1.0, 100.0


def to_clip(p):
    x, y, z = p
    return (x, y, (FAR + NEAR) / (FAR - NEAR) * z + 2 * FAR * NEAR / (FAR - NEAR), -z)


PLANES = [lambda c: c[3] - c[0], lambda c: c[3] + c[0], lambda c: c[3] - c[1],
          lambda c: c[3] + c[1], lambda c: c[3] + c[2], lambda c: c[3] - c[2]]


def clip(poly):
    for plane in PLANES:
        out = []
        for a, b in zip(poly, poly[1:] + poly[:1]):
            da, db = plane(a), plane(b)
            if da >= 0:
                out.append(a)
            if (da >= 0) != (db >= 0):
                t = da / (da - db)
                out.append(tuple(a[i] + t * (b[i] - a[i]) for i in range(4)))
        poly = out
    return poly


def clipped(path, count, width, height):
    tris = obj_triangles(path)
    if len(tris) != count:
        fail("%d triangles, not %d" % (len(tris), count))
    offsets = []
    for t in tris:
        zs = [p[2] for p in t]
        if not (max(zs) > -1 > min(zs)):
            fail("a triangle does not cross the near plane z = -1: %s" % (t,))
        cs = [p[1] - 2 * p[2] for p in t]
        if max(cs) - min(cs) > 2e-6:
            fail("a triangle is not in one plane y = 2 z + c: %s" % (t,))
        offsets.append(sum(cs) / 3)
        poly = clip([to_clip(p) for p in t])
        if len(poly) < 3:
            fail("a triangle is clipped away entirely: %s" % (t,))
        for c in poly:
            wx = (c[0] / c[3] + 1) * width / 2
            wy = (c[1] / c[3] + 1) * height / 2
            if min(tie_distance(wx), tie_distance(wy)) < 1 / 2048 - 1e-9:
                fail("clipped corner (%.6f, %.6f) within 1/2048 of a snapping tie" % (wx, wy))
    offsets.sort()
    gap = min(b - a for a, b in zip(offsets, offsets[1:])) if count > 1 else 1
    if gap < 1e-5:
        fail("two triangles' planes are only %g apart" % gap)


def main(argv):
    kind, path, nums = argv[1], argv[2], [float(a) for a in argv[3:]]
    if kind == "soup":
        soup(path, int(nums[0]), nums[1], nums[2], nums[3])
    elif kind == "lines":
        lines(path, int(nums[0]), nums[1], nums[2], nums[3])
    elif kind == "clipped":
        clipped(path, int(nums[0]), nums[1], nums[2])
    else:
        fail("unknown kind " + kind)


if __name__ == "__main__":
    main(sys.argv)
