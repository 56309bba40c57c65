#!/usr/bin/env python3
"""rast render --trace follows each triangle: clipping, setup, pixels.

usage: triangle_trace.py RAST SCENES WORK

SCENES is the scenes/ folder. It checks the trace of clip-all-six.scene beside
this file (scenes/clip-all-six.scene without its labels; the one triangle crosses all six planes: the polygon after each plane in the
clipper's order, the fan, each piece's setup, and the pixels it drew, which
are the PNG's own), a scene written here with one triangle of each fate
(inside, rejected by the far plane, culled, zero area after snapping, hidden
by the depth test), --trace-object, the limit, and that tracing changes no
byte of the PNG.
"""
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from pixel_history import read_png  # noqa: E402

RAST, SCENES, WORK = sys.argv[1], sys.argv[2], sys.argv[3]
os.makedirs(WORK, exist_ok=True)
failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


def render(scene, png, *extra):
    r = subprocess.run([RAST, "render", scene, "-o", png, "-q", *extra],
                       capture_output=True, text=True)
    return r.returncode, r.stdout, r.stderr


def triangles(trace):
    """{index: text} of each 'triangle N' block of the first object traced."""
    out, cur = {}, None
    for line in trace.splitlines():
        m = re.match(r"triangle (\d+):", line)
        if m:
            cur = int(m.group(1))
            out.setdefault(cur, "")
        elif line.startswith(("object ", "(the triangle trace")):
            cur = None
        if cur is not None:
            out[cur] += line + "\n"
    return out


def stats_written(scene, png):
    _, _, err = render(scene, png, "--stats")
    m = re.search(r"(\d+) written", err)
    return int(m.group(1)) if m else None


# 1. All six planes.
six = os.path.join(os.path.dirname(os.path.abspath(__file__)), "clip-all-six.scene")
png = os.path.join(WORK, "six.png")
rc, out, _ = render(six, png, "--trace")
check(rc == 0, "clip-all-six renders")
t = triangles(out).get(0, "")
planes = re.findall(r"after (\w+) \(", t)
check(planes == ["right", "left", "top", "bottom", "far", "near"],
      "the planes in the clipper's order, got %s" % planes)
check("after near (z > w): 6 vertices" in t, "a hexagon after the near plane")
check("fan of 4 triangles" in t, "the hexagon becomes a fan of 4")
check(t.count("setup of piece") == 4, "four pieces set up")
check(re.search(r"new on v0 -> v1 at t = 0\.7579", t) is not None,
      "the first new vertex with its t")
m = re.search(r"pixels (\d+) covered, (\d+) passed the depth test, (\d+) written", t)
check(m is not None, "the pixel counts")
if m:
    w, h, rows = read_png(png)
    background = bytes([26, 26, 31, 255])  # the scene's 0.1 0.1 0.12
    drawn = sum(1 for row in rows for x in range(w) if row[4 * x:4 * x + 4] != background)
    check(int(m.group(3)) == stats_written(six, png), "the trace's pixels are --stats' pixels")
    # The background's own colour could be drawn too, but is not here.
    check(int(m.group(3)) == drawn, "the trace's pixels are the PNG's: %s against %d"
          % (m.group(3), drawn))

# 2. One triangle of each fate, in one object drawn in order.
fates = os.path.join(WORK, "fates.scene")
with open(fates, "w") as f:
    f.write("""size 64 64
background 0 0 0
object triangles {
    cull back
    vertex -1 -1 -3
    vertex 1 -1 -3
    vertex 0 1 -3
    vertex -1 -1 -50
    vertex 1 -1 -50
    vertex 0 1 -50
    vertex -1 -1 -3
    vertex 0 1 -3
    vertex 1 -1 -3
    vertex 0 0 -3
    vertex 0.001 0 -3
    vertex 0.002 0 -3
    vertex -1 -1 -4
    vertex 1 -1 -4
    vertex 0 1 -4
}
""")
rc, out, _ = render(fates, os.path.join(WORK, "fates.png"), "--trace")
check(rc == 0, "the fates scene renders")
t = triangles(out)
check("inside the volume: set up as it is" in t.get(0, ""), "triangle 0 is inside")
check(re.search(r"pixels \d+ covered", t.get(0, "")) is not None, "triangle 0 draws")
check("rejected: all three vertices fail far (z < -w)" in t.get(1, ""),
      "triangle 1 is beyond the far plane")
check("pixels" not in t.get(1, ""), "a rejected triangle has no pixels")
check("clockwise, the back face; back faces are culled: culled" in t.get(2, ""),
      "triangle 2 is culled")
check("pixels 0 covered" in t.get(2, ""), "a culled triangle covers nothing")
check("zero, so nothing is drawn" in t.get(3, ""), "triangle 3 has no area")
m = re.search(r"pixels (\d+) covered, 0 passed the depth test, 0 written", t.get(4, ""))
check(m is not None and int(m.group(1)) > 0, "triangle 4 is hidden by triangle 0")

# 3. --trace-object.
culling = os.path.join(SCENES, "culling.scene")
rc, out, _ = render(culling, os.path.join(WORK, "one.png"), "--trace-object", "1")
check(rc == 0 and "object 1:" in out and "object 0:" not in out and "object 2:" not in out,
      "--trace-object 1 traces object 1 alone")
rc, _, err = render(culling, os.path.join(WORK, "none.png"), "--trace-object", "9")
check(rc == 2 and "--trace-object 9: the scene has 9 objects" in err,
      "--trace-object past the last object is a usage error: %r" % err)
check(not os.path.exists(os.path.join(WORK, "none.png")), "nothing written for a bad object")

# 4. The limit, and the PNG is the same traced or not.
sphere = os.path.join(SCENES, "sphere-grid.scene")
plain, traced = os.path.join(WORK, "plain.png"), os.path.join(WORK, "traced.png")
render(sphere, plain)
rc, out, _ = render(sphere, traced, "--trace")
check(rc == 0, "sphere-grid renders traced")
check(out.count("\ntriangle ") == 300, "300 triangles traced, got %d" % out.count("\ntriangle "))
check("(the triangle trace stops after 300 triangles; --trace-all prints them all)" in out,
      "the trace says where it stops")
check(open(plain, "rb").read() == open(traced, "rb").read(), "tracing changes no byte")

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
